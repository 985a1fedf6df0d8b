#include "core/io/off.h"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/io/mesh_file.h"
#include "core/io/text_tokens.h"

namespace unfurl {

namespace {

using text::is_space;
using text::next_token;
using text::parse_double;
using text::parse_integer;

using text::shown;

/// Splits text into content lines: comments removed, blank lines skipped, line numbers kept.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}
  /// Next non-blank line content in [b, e); false at the end of the text.
  bool next(const char*& b, const char*& e) {
    const char* lb = nullptr;
    const char* le = nullptr;
    while (unfurl::text::next_line(p_, end_, lb, le)) {
      ++line_;
      le = std::find(lb, le, '#');
      while (lb < le && is_space(*lb)) {
        ++lb;
      }
      while (le > lb && is_space(le[-1])) {
        --le;
      }
      if (lb < le) {
        b = lb;
        e = le;
        return true;
      }
    }
    return false;
  }
  long long line() const { return line_; }

 private:
  const char* p_;
  const char* end_;
  long long line_ = 0;
};

bool is_off_keyword(std::string_view k, std::string& variant_error) {
  if (k.size() < 3 || k.substr(k.size() - 3) != "OFF") {
    return false;
  }
  std::string_view prefix = k.substr(0, k.size() - 3);
  if (prefix.substr(0, 2) == "ST") {
    prefix.remove_prefix(2);
  }
  if (!prefix.empty() && prefix[0] == 'C') {
    prefix.remove_prefix(1);
  }
  if (!prefix.empty() && prefix[0] == 'N') {
    prefix.remove_prefix(1);
  }
  if (!prefix.empty() && (prefix[0] == '4' || prefix[0] == 'n')) {
    variant_error = "unsupported OFF variant '" + std::string(k) + "' (4D or n-dimensional)";
    return true;
  }
  if (!prefix.empty()) {
    return false;
  }
  return true;
}

class OffParser {
 public:
  OffParser(const std::string& path, std::string_view text) : path_(path), text_(text), lines_(text) {}

  TriMesh parse() {
    const char* b = nullptr;
    const char* e = nullptr;
    if (!lines_.next(b, e)) {
      throw IoError(error_message(path_, "empty file"));
    }
    std::string_view key = next_token(b, e);
    std::string variant_error;
    if (!is_off_keyword(key, variant_error)) {
      fail("not an OFF file (expected an OFF header, found '" + shown(key) + "')");
    }
    if (!variant_error.empty()) {
      fail(variant_error);
    }
    std::string_view t = next_token(b, e);
    if (t == "BINARY") {
      fail("binary OFF is not supported");
    }
    if (t.empty()) {
      if (!lines_.next(b, e)) {
        truncated("the vertex and face counts");
      }
      t = next_token(b, e);
    }
    const long long nv = count(t, "vertex count");
    const long long nf = count(next_token(b, e), "face count");
    const std::string_view ne = next_token(b, e);
    if (!ne.empty()) {
      count(ne, "edge count");
    }
    if (!next_token(b, e).empty()) {
      fail("unexpected text after the vertex, face and edge counts");
    }
    if (nv > INT_MAX || nf > INT_MAX) {
      fail("counts too large");
    }

    // Never reserve more than the text could hold (a vertex line has at least 6 characters).
    std::vector<double> V;
    V.reserve(3 * static_cast<std::size_t>(std::min<long long>(nv, static_cast<long long>(text_.size() / 6))));
    for (long long v = 0; v < nv; ++v) {
      if (!lines_.next(b, e)) {
        truncated("vertex " + std::to_string(v) + " (header declares " + std::to_string(nv) + " vertices)");
      }
      for (int c = 0; c < 3; ++c) {
        const std::string_view tok = next_token(b, e);
        if (tok.empty()) {
          fail("vertex " + std::to_string(v) + " needs 3 coordinates");
        }
        double x = 0;
        if (!parse_double(tok, x)) {
          fail("bad number '" + shown(tok) + "' in vertex " + std::to_string(v));
        }
        if (!std::isfinite(x)) {
          throw InvalidInput(error_message(path_, "vertex " + std::to_string(v) + " has a non-finite coordinate (" +
                                                      (std::isnan(x) ? "NaN"
                                                       : x > 0       ? "Inf"
                                                                     : "-Inf") +
                                                      ")"));
        }
        V.push_back(x);
      }
    }
    std::vector<int> F;
    F.reserve(3 * static_cast<std::size_t>(std::min<long long>(nf, static_cast<long long>(text_.size() / 8))));
    std::vector<int> corners;
    for (long long f = 0; f < nf; ++f) {
      if (!lines_.next(b, e)) {
        truncated("face " + std::to_string(f) + " (header declares " + std::to_string(nf) + " faces)");
      }
      long long n = 0;
      const std::string_view tok = next_token(b, e);
      if (!parse_integer(tok, n)) {
        fail("bad corner count '" + shown(tok) + "' in face " + std::to_string(f));
      }
      if (n < 3) {
        fail("face " + std::to_string(f) + " has " + std::to_string(n) + " corners (at least 3 needed)");
      }
      corners.clear();
      for (long long k = 0; k < n; ++k) {
        const std::string_view it = next_token(b, e);
        if (it.empty()) {
          fail("face " + std::to_string(f) + " lists " + std::to_string(k) + " of its " + std::to_string(n) +
               " corners");
        }
        long long idx = 0;
        if (!parse_integer(it, idx)) {
          fail("bad vertex index '" + shown(it) + "' in face " + std::to_string(f));
        }
        if (idx < 0 || idx >= nv) {
          throw InvalidInput(error_message(path_, "line " + std::to_string(lines_.line()) + ": face " +
                                                      std::to_string(f) + " index " + std::to_string(idx) +
                                                      " out of range (" + std::to_string(nv) + " vertices)"));
        }
        corners.push_back(static_cast<int>(idx));
      }
      if (F.size() / 3 + static_cast<std::size_t>(n - 2) > static_cast<std::size_t>(INT_MAX)) {
        fail("too many faces");
      }
      for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
        F.insert(F.end(), {corners[0], corners[i], corners[i + 1]});
      }
    }
    if (lines_.next(b, e)) {
      fail("unexpected content after the " + std::to_string(nf) + " faces declared in the header");
    }
    TriMesh m;
    m.V = Eigen::Map<const MatrixX3d>(V.data(), static_cast<Eigen::Index>(nv), 3);
    m.F = Eigen::Map<const MatrixX3i>(F.data(), static_cast<Eigen::Index>(F.size() / 3), 3);
    return m;
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw IoError(error_message(path_, "line " + std::to_string(lines_.line()) + ": " + reason));
  }
  [[noreturn]] void truncated(const std::string& missing) const {
    throw IoError(error_message(path_, "truncated: file ends before " + missing));
  }
  long long count(std::string_view t, const char* what) const {
    long long n = 0;
    if (t.empty()) {
      fail(std::string("missing ") + what);
    }
    if (!parse_integer(t, n) || n < 0) {
      fail(std::string("bad ") + what + " '" + shown(t) + "'");
    }
    return n;
  }

  const std::string& path_;
  std::string_view text_;
  LineReader lines_;
};

void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

}  // namespace

TriMesh read_off(const std::string& path) {
  const std::string text = read_file_bytes(path);
  return OffParser(path, text).parse();
}

TriMesh read_off_bytes(std::string_view bytes, const std::string& name) { return OffParser(name, bytes).parse(); }

void write_off(const std::string& path, const TriMesh& mesh) { write_file_bytes(path, off_text(mesh, path)); }

std::string off_text(const TriMesh& mesh, const std::string& path) {
  require_writable(mesh, path);
  std::string out;
  out.reserve(static_cast<std::size_t>(mesh.num_vertices()) * 40 + static_cast<std::size_t>(mesh.num_faces()) * 24 +
              32);
  out += "OFF\n" + std::to_string(mesh.num_vertices()) + " " + std::to_string(mesh.num_faces()) + " 0\n";
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    for (int c = 0; c < 3; ++c) {
      if (c) {
        out += ' ';
      }
      append_number(out, mesh.V(v, c));
    }
    out += '\n';
  }
  for (int f = 0; f < mesh.num_faces(); ++f) {
    out += "3 " + std::to_string(mesh.F(f, 0)) + " " + std::to_string(mesh.F(f, 1)) + " " +
           std::to_string(mesh.F(f, 2)) + "\n";
  }
  return out;
}

}  // namespace unfurl
