#include "core/io/stl.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "core/io/mesh_file.h"
#include "core/io/text_tokens.h"
#include "core/io/weld_positions.h"

namespace unfurl {

namespace {

using text::non_finite_name;

using text::shown;

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) {
    return false;
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char ca = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (ca != b[i]) {
      return false;
    }
  }
  return true;
}

std::uint32_t le_u32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(u[0]) | static_cast<std::uint32_t>(u[1]) << 8 |
         static_cast<std::uint32_t>(u[2]) << 16 | static_cast<std::uint32_t>(u[3]) << 24;
}

float le_f32(const char* p) {
  const std::uint32_t bits = le_u32(p);
  float f = 0;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// 84 + 50 n, the size of a binary STL of n facets.
unsigned long long binary_size(std::uint32_t n) { return 84ULL + 50ULL * n; }

TriMesh read_binary(std::string_view b, const std::string& name) {
  const std::uint32_t n = le_u32(b.data() + 80);
  if (n == 0) {
    throw IoError(error_message(name, "binary STL with no facets"));
  }
  if (3ULL * n > static_cast<unsigned long long>(INT_MAX)) {
    throw IoError(error_message(name, "too many facets (" + std::to_string(n) + ")"));
  }
  std::vector<double> P(9 * static_cast<std::size_t>(n));
  std::vector<int> corners(3 * static_cast<std::size_t>(n));
  for (std::uint32_t f = 0; f < n; ++f) {
    const char* rec = b.data() + 84 + 50 * static_cast<std::size_t>(f);
    for (int k = 0; k < 9; ++k) {
      const double x = le_f32(rec + 12 + 4 * k);
      if (!std::isfinite(x)) {
        throw InvalidInput(error_message(
            name, "facet " + std::to_string(f) + " has a non-finite coordinate (" + non_finite_name(x) + ")"));
      }
      P[9 * static_cast<std::size_t>(f) + k] = x;
    }
    for (int k = 0; k < 3; ++k) {
      corners[3 * static_cast<std::size_t>(f) + k] = static_cast<int>(3 * f + k);
    }
  }
  return weld_positions(P, corners);
}

/// ASCII STL as a stream of whitespace-separated words with line numbers.
class AsciiStl {
 public:
  AsciiStl(std::string_view text, const std::string& name)
      : p_(text.data()), end_(text.data() + text.size()), name_(name) {}

  TriMesh parse() {
    std::string_view w = word();
    if (!iequals(w, "solid")) {
      fail("not an STL file (expected 'solid', found '" + shown(w) + "')");
    }
    skip_line();  // the solid's name
    for (;;) {
      w = word();
      if (w.empty()) {
        fail("file ends before 'endsolid'");
      }
      if (iequals(w, "endsolid")) {
        skip_line();
        w = word();
        if (w.empty()) {
          break;
        }
        if (!iequals(w, "solid")) {
          fail("unexpected '" + shown(w) + "' after 'endsolid'");
        }
        skip_line();
        continue;
      }
      if (!iequals(w, "facet")) {
        fail("expected 'facet' or 'endsolid', found '" + shown(w) + "'");
      }
      facet();
    }
    if (corners_.empty()) {
      throw IoError(error_message(name_, "no facets"));
    }
    return weld_positions(P_, corners_);
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw IoError(error_message(name_, "line " + std::to_string(line_) + ": " + reason));
  }

  // Next word; empty at the end of the text. Counts lines (LF, CRLF, CR).
  std::string_view word() { return text::next_word(p_, end_, line_); }

  void skip_line() {
    while (p_ < end_ && *p_ != '\n' && *p_ != '\r') {
      ++p_;
    }
  }

  void expect(std::string_view keyword) {
    const std::string_view w = word();
    if (!iequals(w, keyword)) {
      fail("expected '" + std::string(keyword) + "', found '" + (w.empty() ? std::string("end of file") : shown(w)) +
           "'");
    }
  }

  double number(const char* what) {
    const std::string_view w = word();
    double x = 0;
    if (w.empty()) {
      fail(std::string("file ends inside a ") + what);
    }
    if (!text::parse_double(w, x)) {
      fail("bad number '" + shown(w) + "' in a " + what);
    }
    return x;
  }

  void facet() {
    const long long f = facets_++;
    expect("normal");
    for (int c = 0; c < 3; ++c) {
      number("facet normal");  // ignored: the winding gives the orientation
    }
    expect("outer");
    expect("loop");
    const int first = static_cast<int>(P_.size() / 3);
    int n = 0;
    for (;;) {
      const std::string_view w = word();
      if (iequals(w, "endloop")) {
        break;
      }
      if (!iequals(w, "vertex")) {
        fail("expected 'vertex' or 'endloop', found '" + (w.empty() ? std::string("end of file") : shown(w)) + "'");
      }
      for (int c = 0; c < 3; ++c) {
        const double x = number("vertex");
        if (!std::isfinite(x)) {
          throw InvalidInput(error_message(name_, "line " + std::to_string(line_) + ": facet " + std::to_string(f) +
                                                      " has a non-finite coordinate (" + non_finite_name(x) + ")"));
        }
        P_.push_back(x);
      }
      if (P_.size() / 3 >= static_cast<std::size_t>(INT_MAX / 3)) {
        fail("too many vertices");
      }
      ++n;
    }
    if (n < 3) {
      fail("facet " + std::to_string(f) + " has " + std::to_string(n) + " vertices (at least 3 needed)");
    }
    for (int i = 1; i + 1 < n; ++i) {
      corners_.insert(corners_.end(), {first, first + i, first + i + 1});
    }
    expect("endfacet");
  }

  const char* p_;
  const char* end_;
  const std::string& name_;
  long long line_ = 1;
  long long facets_ = 0;
  std::vector<double> P_;
  std::vector<int> corners_;
};

// A binary STL (of at least 84 bytes) whose size is not 84 + 50 x its facet count.
[[noreturn]] void binary_size_error(std::string_view bytes, const std::string& name, const std::string& suffix) {
  const std::uint32_t n = le_u32(bytes.data() + 80);
  const unsigned long long need = binary_size(n);
  throw IoError(error_message(
      name, std::string(need > bytes.size() ? "truncated binary STL" : "binary STL with trailing bytes") +
                ": header declares " + std::to_string(n) + " facets (84 + 50 x " + std::to_string(n) + " = " +
                std::to_string(need) + " bytes), the file has " + std::to_string(bytes.size()) + suffix));
}

bool starts_with_solid(std::string_view b) {
  std::size_t i = 0;
  while (i < b.size() && (text::is_space(b[i]) || b[i] == '\n' || b[i] == '\r')) {
    ++i;
  }
  return b.size() - i >= 5 && iequals(b.substr(i, 5), "solid");
}

}  // namespace

TriMesh read_stl_bytes(std::string_view bytes, const std::string& name) {
  if (bytes.empty()) {
    throw IoError(error_message(name, "empty file"));
  }
  const bool binary_fits = bytes.size() >= 84 && binary_size(le_u32(bytes.data() + 80)) == bytes.size();
  if (binary_fits) {
    return read_binary(bytes, name);
  }
  if (starts_with_solid(bytes)) {
    try {
      return AsciiStl(bytes, name).parse();
    } catch (const IoError& e) {
      // A text file is ASCII STL gone wrong; name the binary reading only for a file with binary bytes.
      const bool text_only = std::all_of(bytes.begin(), bytes.end(), [](char ch) {
        const auto u = static_cast<unsigned char>(ch);
        return (u >= 32 && u < 127) || (u >= 9 && u <= 13);
      });
      if (bytes.size() < 84 || text_only) {
        throw;
      }
      // Binary bytes after "solid": most likely a binary STL of the wrong size; say both readings.
      const std::string ascii = e.what();
      const std::string prefix = name + ": ";
      binary_size_error(
          bytes, name, " (nor ASCII STL: " + (ascii.rfind(prefix, 0) == 0 ? ascii.substr(prefix.size()) : ascii) + ")");
    }
  }
  if (bytes.size() < 84) {
    throw IoError(error_message(name, "not an STL file (" + std::to_string(bytes.size()) +
                                          " bytes: shorter than a binary STL header, and no 'solid' keyword)"));
  }
  binary_size_error(bytes, name, "");
}

TriMesh read_stl(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  return read_stl_bytes(bytes, path);
}

}  // namespace unfurl
