#include "core/io/obj.h"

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

using text::non_finite_name;

using text::shown;

class ObjParser {
 public:
  explicit ObjParser(const std::string& path) : path_(path) {}

  TriMesh parse(std::string_view text) {
    const char* p = text.data();
    const char* end = p + text.size();
    bool any_content = false;
    const char* b = nullptr;
    const char* e = nullptr;
    while (unfurl::text::next_line(p, end, b, e)) {
      ++line_;
      const char* q = b;
      while (q < e && is_space(*q)) {
        ++q;
      }
      if (q < e) {
        any_content = true;
      }
      parse_line(q, e);
    }
    if (!any_content) {
      throw IoError(error_message(path_, "empty file"));
    }
    if (V_.empty() && fv_.empty()) {
      throw IoError(error_message(path_, "no vertices or faces found"));
    }
    const long long nv = static_cast<long long>(V_.size() / 3);
    const long long nt = static_cast<long long>(UV_.size() / 2);
    for (const Deferred& d : deferred_) {
      const long long limit = d.uv ? nt : nv;
      if (d.raw > limit) {
        throw InvalidInput(error_message(path_, "line " + std::to_string(d.line) + ": " + (d.uv ? "texture" : "face") +
                                                    " index " + std::to_string(d.raw) + " out of range (" +
                                                    std::to_string(limit) +
                                                    (d.uv ? " texture coordinates)" : " vertices)")));
      }
    }
    TriMesh m;
    m.V = Eigen::Map<const MatrixX3d>(V_.data(), static_cast<Eigen::Index>(nv), 3);
    m.F = Eigen::Map<const MatrixX3i>(fv_.data(), static_cast<Eigen::Index>(fv_.size() / 3), 3);
    if (faces_have_uv_ == 1) {
      m.UV = Eigen::Map<const MatrixX2d>(UV_.data(), static_cast<Eigen::Index>(nt), 2);
      m.FUV = Eigen::Map<const MatrixX3i>(ft_.data(), static_cast<Eigen::Index>(ft_.size() / 3), 3);
    }
    return m;
  }

 private:
  struct Deferred {
    long long line;
    long long raw;
    bool uv;
  };

  [[noreturn]] void fail(const std::string& reason) const {
    throw IoError(error_message(path_, "line " + std::to_string(line_) + ": " + reason));
  }
  [[noreturn]] void invalid(const std::string& reason) const {
    throw InvalidInput(error_message(path_, "line " + std::to_string(line_) + ": " + reason));
  }

  void parse_line(const char* p, const char* end) {
    if (p == end || *p == '#') {
      return;
    }
    const std::string_view key = next_token(p, end);
    if (key == "v") {
      parse_vertex(p, end);
    } else if (key == "vt") {
      parse_texcoord(p, end);
    } else if (key == "f" || key == "fo") {
      parse_face(p, end);
    }
    // vn, vp, l, p, o, g, s, usemtl, mtllib and anything else: ignored.
  }

  double number(std::string_view t, const char* what) const {
    double x = 0;
    if (!parse_double(t, x)) {
      fail(std::string("bad number '") + shown(t) + "' in " + what);
    }
    return x;
  }

  void parse_vertex(const char* p, const char* end) {
    const long long id = static_cast<long long>(V_.size() / 3);
    for (int c = 0; c < 3; ++c) {
      const std::string_view t = next_token(p, end);
      if (t.empty() || t[0] == '#') {
        fail("vertex needs 3 coordinates");
      }
      const double x = number(t, "vertex");
      if (!std::isfinite(x)) {
        invalid("vertex " + std::to_string(id) + " has a non-finite coordinate (" + non_finite_name(x) + ")");
      }
      V_.push_back(x);
    }
    if (id >= INT_MAX) {
      fail("too many vertices");
    }
  }

  void parse_texcoord(const char* p, const char* end) {
    const long long id = static_cast<long long>(UV_.size() / 2);
    for (int c = 0; c < 2; ++c) {
      const std::string_view t = next_token(p, end);
      if (t.empty() || t[0] == '#') {
        if (c == 0) {
          fail("texture coordinate needs at least 1 value");
        }
        UV_.push_back(0.0);
        break;
      }
      const double x = number(t, "texture coordinate");
      if (!std::isfinite(x)) {
        invalid("texture coordinate " + std::to_string(id) + " has a non-finite value (" + non_finite_name(x) + ")");
      }
      UV_.push_back(x);
    }
    if (id >= INT_MAX) {
      fail("too many texture coordinates");
    }
  }

  int resolve(std::string_view t, bool uv) {
    long long raw = 0;
    if (!parse_integer(t, raw)) {
      fail(std::string("bad ") + (uv ? "texture" : "vertex") + " index '" + shown(t) + "'");
    }
    const long long count = uv ? static_cast<long long>(UV_.size() / 2) : static_cast<long long>(V_.size() / 3);
    const char* kind = uv ? "texture" : "face";
    const char* things = uv ? " texture coordinates)" : " vertices)";
    if (raw == 0) {
      invalid(std::string(kind) + " index 0 is invalid (OBJ indices start at 1)");
    }
    if (raw < 0) {
      const long long idx = count + raw;
      if (idx < 0) {
        invalid(std::string(kind) + " index " + std::to_string(raw) + " out of range (" + std::to_string(count) +
                things);
      }
      return static_cast<int>(idx);
    }
    if (raw > INT_MAX) {
      invalid(std::string(kind) + " index " + std::to_string(raw) + " out of range (" + std::to_string(count) + things);
    }
    if (raw > count) {
      deferred_.push_back({line_, raw, uv});
    }
    return static_cast<int>(raw - 1);
  }

  void parse_face(const char* p, const char* end) {
    corner_v_.clear();
    corner_t_.clear();
    int with_uv = -1;
    for (;;) {
      const std::string_view t = next_token(p, end);
      if (t.empty() || t[0] == '#') {
        break;
      }
      const std::size_t s1 = t.find('/');
      const std::string_view tv = t.substr(0, s1);
      std::string_view tt;
      if (s1 != std::string_view::npos) {
        const std::string_view rest = t.substr(s1 + 1);
        const std::size_t s2 = rest.find('/');
        tt = rest.substr(0, s2);
        if (s2 != std::string_view::npos && rest.substr(s2 + 1).find('/') != std::string_view::npos) {
          fail("bad face corner '" + shown(t) + "'");
        }
      }
      const int has = tt.empty() ? 0 : 1;
      if (with_uv >= 0 && has != with_uv) {
        fail("face mixes corners with and without texture coordinates");
      }
      with_uv = has;
      corner_v_.push_back(resolve(tv, false));
      if (has) {
        corner_t_.push_back(resolve(tt, true));
      }
    }
    const std::size_t n = corner_v_.size();
    if (n < 3) {
      fail("face with " + std::to_string(n) + " corner" + (n == 1 ? "" : "s") + " (at least 3 needed)");
    }
    if (faces_have_uv_ < 0) {
      faces_have_uv_ = with_uv;
    } else if (faces_have_uv_ != with_uv) {
      invalid(with_uv ? "face has texture coordinates but earlier faces do not"
                      : "face has no texture coordinates but earlier faces do");
    }
    if (fv_.size() / 3 + (n - 2) > static_cast<std::size_t>(INT_MAX)) {
      fail("too many faces");
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
      fv_.insert(fv_.end(), {corner_v_[0], corner_v_[i], corner_v_[i + 1]});
      if (with_uv) {
        ft_.insert(ft_.end(), {corner_t_[0], corner_t_[i], corner_t_[i + 1]});
      }
    }
  }

  const std::string& path_;
  long long line_ = 0;
  int faces_have_uv_ = -1;  // -1 no face yet, 0 faces without vt, 1 faces with vt
  std::vector<double> V_, UV_;
  std::vector<int> fv_, ft_;
  std::vector<int> corner_v_, corner_t_;
  std::vector<Deferred> deferred_;
};

void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

void append_index(std::string& out, long long i) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, i);
  out.append(buf, r.ptr);
}

}  // namespace

TriMesh read_obj(const std::string& path) {
  const std::string text = read_file_bytes(path);
  return ObjParser(path).parse(text);
}

TriMesh read_obj_bytes(std::string_view bytes, const std::string& name) { return ObjParser(name).parse(bytes); }

void write_obj(const std::string& path, const TriMesh& mesh) { write_file_bytes(path, obj_text(mesh, path)); }

std::string obj_text(const TriMesh& mesh, const std::string& path) {
  require_writable(mesh, path);
  const bool uv = mesh.has_uv();
  std::string out;
  out.reserve(static_cast<std::size_t>(mesh.num_vertices()) * 40 + static_cast<std::size_t>(mesh.num_faces()) * 30 +
              static_cast<std::size_t>(mesh.UV.rows()) * 28 + 64);
  out += "# unfurl OBJ: " + std::to_string(mesh.num_vertices()) + " vertices, " + std::to_string(mesh.num_faces()) +
         " faces\n";
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    out += "v";
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      append_number(out, mesh.V(v, c));
    }
    out += '\n';
  }
  if (uv) {
    for (int t = 0; t < mesh.UV.rows(); ++t) {
      out += "vt ";
      append_number(out, mesh.UV(t, 0));
      out += ' ';
      append_number(out, mesh.UV(t, 1));
      out += '\n';
    }
  }
  for (int f = 0; f < mesh.num_faces(); ++f) {
    out += 'f';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_index(out, static_cast<long long>(mesh.F(f, k)) + 1);
      if (uv) {
        out += '/';
        append_index(out, static_cast<long long>(mesh.FUV(f, k)) + 1);
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace unfurl
