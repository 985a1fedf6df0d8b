#include "core/io/ply.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "core/error.h"
#include "core/io/mesh_file.h"
#include "core/io/text_tokens.h"

namespace unfurl {

namespace {

using text::non_finite_name;

using text::shown;

enum class Type { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<Type> type_named(std::string_view t) {
  if (t == "char" || t == "int8") return Type::i8;
  if (t == "uchar" || t == "uint8") return Type::u8;
  if (t == "short" || t == "int16") return Type::i16;
  if (t == "ushort" || t == "uint16") return Type::u16;
  if (t == "int" || t == "int32") return Type::i32;
  if (t == "uint" || t == "uint32") return Type::u32;
  if (t == "float" || t == "float32") return Type::f32;
  if (t == "double" || t == "float64") return Type::f64;
  return std::nullopt;
}

std::size_t type_size(Type t) {
  switch (t) {
    case Type::i8:
    case Type::u8:
      return 1;
    case Type::i16:
    case Type::u16:
      return 2;
    case Type::i32:
    case Type::u32:
    case Type::f32:
      return 4;
    case Type::f64:
      return 8;
  }
  return 8;
}

bool is_integer_type(Type t) { return t != Type::f32 && t != Type::f64; }

struct Property {
  std::string name;
  bool list = false;
  Type count_type = Type::u8;  ///< lists only
  Type type = Type::f32;       ///< the scalar's type, or the list items' type
};

struct Element {
  std::string name;
  unsigned long long count = 0;
  std::vector<Property> props;
  int find(std::string_view n) const {
    for (std::size_t i = 0; i < props.size(); ++i) {
      if (props[i].name == n) return static_cast<int>(i);
    }
    return -1;
  }
};

enum class Format { ascii, binary_le, binary_be };

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t data_begin = 0;  ///< offset of the first byte after end_header's line end
};

[[noreturn]] void header_fail(const std::string& name, long long line, const std::string& reason) {
  throw IoError(error_message(name, "header line " + std::to_string(line) + ": " + reason));
}

Header parse_header(std::string_view bytes, const std::string& name, std::vector<std::string>& notes) {
  Header h;
  long long unknown_lines = 0;
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  const char* b = nullptr;
  const char* e = nullptr;
  long long line = 0;
  bool format_seen = false;
  for (;;) {
    if (!text::next_line(p, end, b, e)) {
      if (line == 0) throw IoError(error_message(name, "empty file"));
      throw IoError(error_message(name, "header has no end_header line"));
    }
    ++line;
    const std::string_view key = text::next_token(b, e);
    if (line == 1) {
      if (key != "ply" || !text::next_token(b, e).empty()) {
        throw IoError(
            error_message(name, "not a PLY file (expected 'ply' on the first line, found '" + shown(key) + "')"));
      }
      continue;
    }
    if (key == "end_header") {
      break;
    }
    if (key == "comment" || key == "obj_info" || key.empty()) {
      continue;
    }
    if (key == "format") {
      const std::string_view f = text::next_token(b, e);
      const std::string_view version = text::next_token(b, e);
      if (f == "ascii") {
        h.format = Format::ascii;
      } else if (f == "binary_little_endian") {
        h.format = Format::binary_le;
      } else if (f == "binary_big_endian") {
        h.format = Format::binary_be;
      } else {
        header_fail(name, line,
                    "unknown format '" + shown(f) + "' (expected ascii, binary_little_endian or binary_big_endian)");
      }
      if (version != "1.0" && version != "1") {
        header_fail(name, line, "unsupported PLY version '" + shown(version) + "' (expected 1.0)");
      }
      format_seen = true;
    } else if (key == "element") {
      Element el;
      el.name = std::string(text::next_token(b, e));
      const std::string_view c = text::next_token(b, e);
      long long n = 0;
      if (el.name.empty() || !text::parse_integer(c, n) || n < 0) {
        header_fail(name, line, "bad element line (expected 'element NAME COUNT')");
      }
      el.count = static_cast<unsigned long long>(n);
      h.elements.push_back(std::move(el));
    } else if (key == "property") {
      if (h.elements.empty()) {
        header_fail(name, line, "property before any element");
      }
      Property pr;
      std::string_view t = text::next_token(b, e);
      if (t == "list") {
        pr.list = true;
        const std::string_view ct = text::next_token(b, e);
        const auto cty = type_named(ct);
        if (!cty || !is_integer_type(*cty)) {
          header_fail(name, line, "bad list count type '" + shown(ct) + "'");
        }
        pr.count_type = *cty;
        t = text::next_token(b, e);
      }
      const auto ty = type_named(t);
      if (!ty) {
        header_fail(name, line, "unknown property type '" + shown(t) + "'");
      }
      pr.type = *ty;
      pr.name = std::string(text::next_token(b, e));
      if (pr.name.empty()) {
        header_fail(name, line, "property without a name");
      }
      h.elements.back().props.push_back(std::move(pr));
    } else if (unknown_lines++ == 0) {
      notes.push_back("header line " + std::to_string(line) + " skipped: unknown keyword '" + shown(key) +
                      "' (a comment without 'comment'?)");
    }
  }
  if (unknown_lines > 1)
    notes.push_back(std::to_string(unknown_lines - 1) + " more header line" + (unknown_lines > 2 ? "s" : "") +
                    " with an unknown keyword skipped");
  if (!format_seen) {
    throw IoError(error_message(name, "header has no format line"));
  }
  h.data_begin = static_cast<std::size_t>(p - bytes.data());
  return h;
}

/// The values of the body, one at a time, in ASCII or binary.
class Body {
 public:
  Body(std::string_view bytes, std::size_t begin, Format f, const std::string& name)
      : p_(bytes.data() + begin), end_(bytes.data() + bytes.size()), format_(f), name_(name) {}

  /// The next value of type t as a double; `what` names it in errors ("vertex 3").
  double read(Type t, const std::string& what) {
    if (format_ == Format::ascii) {
      const std::string_view w = word();
      if (w.empty()) {
        truncated(what);
      }
      double x = 0;
      if (!text::parse_double(w, x)) {
        fail("line " + std::to_string(line_) + ": bad number '" + shown(w) + "' in " + what);
      }
      return x;
    }
    const std::size_t n = type_size(t);
    if (static_cast<std::size_t>(end_ - p_) < n) {
      truncated(what);
    }
    unsigned char u[8];
    std::memcpy(u, p_, n);
    p_ += n;
    if (format_ == Format::binary_be) {
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(u[i], u[n - 1 - i]);
    }
    switch (t) {
      case Type::i8:
        return static_cast<double>(static_cast<std::int8_t>(u[0]));
      case Type::u8:
        return static_cast<double>(u[0]);
      case Type::i16: {
        std::int16_t v;
        std::memcpy(&v, u, 2);
        return v;
      }
      case Type::u16: {
        std::uint16_t v;
        std::memcpy(&v, u, 2);
        return v;
      }
      case Type::i32: {
        std::int32_t v;
        std::memcpy(&v, u, 4);
        return v;
      }
      case Type::u32: {
        std::uint32_t v;
        std::memcpy(&v, u, 4);
        return v;
      }
      case Type::f32: {
        float v;
        std::memcpy(&v, u, 4);
        return v;
      }
      case Type::f64: {
        double v;
        std::memcpy(&v, u, 8);
        return v;
      }
    }
    return 0;
  }

  /// Throws unless nothing but white space is left (ASCII) or no byte is left (binary).
  void require_end() {
    if (format_ == Format::ascii) {
      const std::string_view w = word();
      if (!w.empty()) {
        fail("line " + std::to_string(line_) + ": unexpected '" + shown(w) + "' after the last element");
      }
    } else if (p_ != end_) {
      fail(std::to_string(end_ - p_) + " unexpected bytes after the last element");
    }
  }

  [[noreturn]] void fail(const std::string& reason) const { throw IoError(error_message(name_, reason)); }
  [[noreturn]] void truncated(const std::string& what) const {
    throw IoError(error_message(name_, "truncated: file ends inside " + what));
  }
  long long line() const { return line_; }
  bool ascii() const { return format_ == Format::ascii; }

 private:
  std::string_view word() { return text::next_word(p_, end_, line_); }

  const char* p_;
  const char* end_;
  Format format_;
  const std::string& name_;
  long long line_ = 1;  // of the body; set from the header's length by the parser
  friend class PlyParser;
};

class PlyParser {
 public:
  PlyParser(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  MeshFileContent parse() {
    MeshFileContent out;
    const Header h = parse_header(bytes_, name_, out.notes);
    check_sizes(h);
    const Element* vertex = nullptr;
    const Element* face = nullptr;
    for (const Element& el : h.elements) {
      if (el.name == "vertex" && !vertex) vertex = &el;
      if (el.name == "face" && !face) face = &el;
    }
    if (!vertex) throw IoError(error_message(name_, "header has no vertex element"));
    const int ix = vertex->find("x"), iy = vertex->find("y"), iz = vertex->find("z");
    if (ix < 0 || iy < 0 || iz < 0) {
      throw IoError(error_message(name_, std::string("vertex element has no property ") + (ix < 0   ? "x"
                                                                                           : iy < 0 ? "y"
                                                                                                    : "z")));
    }
    for (int i : {ix, iy, iz}) {
      if (vertex->props[i].list)
        throw IoError(error_message(name_, "vertex property " + vertex->props[i].name + " is a list"));
    }
    int iu = -1, iv = -1;
    for (const auto& [a, b] :
         {std::pair{"s", "t"}, {"u", "v"}, {"texture_u", "texture_v"}, {"texture_s", "texture_t"}}) {
      const int ia = vertex->find(a), ib = vertex->find(b);
      if (ia >= 0 && ib >= 0 && !vertex->props[ia].list && !vertex->props[ib].list) {
        iu = ia;
        iv = ib;
        break;
      }
    }
    if (!face) throw IoError(error_message(name_, "header has no face element (a point cloud?)"));
    int ifl = face->find("vertex_indices");
    if (ifl < 0) ifl = face->find("vertex_index");
    if (ifl < 0) throw IoError(error_message(name_, "face element has no list vertex_indices (or vertex_index)"));
    if (!face->props[ifl].list)
      throw IoError(error_message(name_, "face property " + face->props[ifl].name + " is not a list"));
    if (vertex->count > static_cast<unsigned long long>(INT_MAX)) {
      throw IoError(error_message(name_, "too many vertices (" + std::to_string(vertex->count) + ")"));
    }
    nv_ = static_cast<long long>(vertex->count);

    Body body(bytes_, h.data_begin, h.format, name_);
    body.line_ = header_lines_ + 1;
    for (const Element& el : h.elements) {
      if (el.props.empty()) continue;  // nothing stored, however many
      const bool is_vertex = &el == vertex, is_face = &el == face;
      if (is_vertex) {
        V_.reserve(3 * static_cast<std::size_t>(el.count));
        if (iu >= 0) UV_.reserve(2 * static_cast<std::size_t>(el.count));
      }
      for (unsigned long long k = 0; k < el.count; ++k) {
        for (std::size_t pi = 0; pi < el.props.size(); ++pi) {
          const Property& pr = el.props[pi];
          const int ipr = static_cast<int>(pi);
          if (!pr.list) {
            const double x = body.read(pr.type, what(el, k));
            if (is_vertex) {
              if (ipr == ix || ipr == iy || ipr == iz || ipr == iu || ipr == iv) {
                if (!std::isfinite(x)) {
                  throw InvalidInput(error_message(
                      name_, (ipr == iu || ipr == iv ? "texture coordinate of vertex " : "vertex ") +
                                 std::to_string(k) + " has a non-finite " +
                                 (ipr == iu || ipr == iv ? "value (" : "coordinate (") + non_finite_name(x) + ")"));
                }
              }
              if (ipr == ix) xyz_[0] = x;
              if (ipr == iy) xyz_[1] = x;
              if (ipr == iz) xyz_[2] = x;
              if (ipr == iu) uv_[0] = x;
              if (ipr == iv) uv_[1] = x;
            }
            continue;
          }
          const double c = body.read(pr.count_type, what(el, k));
          if (!(c >= 0) || c != std::floor(c) || c > 1e18) {
            fail_at(body, "bad list count in " + what(el, k));
          }
          const auto n = static_cast<unsigned long long>(c);
          const bool corners = is_face && ipr == ifl;
          if (corners) {
            if (n < 3)
              fail_at(body, "face " + std::to_string(k) + " has " + std::to_string(n) + " corners (at least 3 needed)");
            poly_.clear();
          }
          for (unsigned long long j = 0; j < n; ++j) {
            const double x = body.read(pr.type, what(el, k));
            if (corners) {
              if (x != std::floor(x) || x < 0 || x >= static_cast<double>(nv_)) {
                throw InvalidInput(
                    error_message(name_, (body.ascii() ? "line " + std::to_string(body.line()) + ": " : std::string()) +
                                             "face " + std::to_string(k) + " index " + index_text(x) +
                                             " out of range (" + std::to_string(nv_) + " vertices)"));
              }
              poly_.push_back(static_cast<int>(x));
            }
          }
          if (corners) {
            if (F_.size() / 3 + (poly_.size() - 2) > static_cast<std::size_t>(INT_MAX)) fail_at(body, "too many faces");
            for (std::size_t i = 1; i + 1 < poly_.size(); ++i) F_.insert(F_.end(), {poly_[0], poly_[i], poly_[i + 1]});
          }
        }
        if (is_vertex) {
          V_.insert(V_.end(), xyz_, xyz_ + 3);
          if (iu >= 0) UV_.insert(UV_.end(), uv_, uv_ + 2);
        }
      }
    }
    body.require_end();
    if (F_.empty()) throw IoError(error_message(name_, "no faces (face element of 0 faces: a point cloud?)"));
    TriMesh& m = out.mesh;
    m.V = Eigen::Map<const MatrixX3d>(V_.data(), static_cast<Eigen::Index>(nv_), 3);
    m.F = Eigen::Map<const MatrixX3i>(F_.data(), static_cast<Eigen::Index>(F_.size() / 3), 3);
    if (iu >= 0) {
      m.UV = Eigen::Map<const MatrixX2d>(UV_.data(), static_cast<Eigen::Index>(nv_), 2);
      m.FUV = m.F;
    }
    return out;
  }

 private:
  static std::string what(const Element& el, unsigned long long k) { return el.name + " " + std::to_string(k); }
  static std::string index_text(double x) {
    if (x == std::floor(x) && std::abs(x) < 1e18) return std::to_string(static_cast<long long>(x));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
  }
  [[noreturn]] void fail_at(const Body& body, const std::string& reason) const {
    throw IoError(
        error_message(name_, (body.ascii() ? "line " + std::to_string(body.line()) + ": " : std::string()) + reason));
  }

  // Refuses counts the body cannot hold, before anything is allocated: a binary instance takes at
  // least the sizes of its scalars and list counts; an ASCII value at least two characters.
  void check_sizes(const Header& h) {
    header_lines_ = 0;
    for (std::size_t i = 0; i < h.data_begin; ++i) {
      if (bytes_[i] == '\n' || (bytes_[i] == '\r' && (i + 1 >= h.data_begin || bytes_[i + 1] != '\n'))) ++header_lines_;
    }
    const unsigned long long avail = bytes_.size() - h.data_begin;
    long double need = 0;
    for (const Element& el : h.elements) {
      unsigned long long per = 0;
      for (const Property& pr : el.props) {
        per += h.format == Format::ascii ? 2 : type_size(pr.list ? pr.count_type : pr.type);
      }
      need += static_cast<long double>(per) * static_cast<long double>(el.count);
    }
    if (h.format == Format::ascii) need -= 1;  // the last value needs no separator
    if (need > static_cast<long double>(avail)) {
      throw IoError(error_message(
          name_, "truncated: the header's element counts need at least " +
                     std::to_string(static_cast<unsigned long long>(std::min<long double>(
                         need, static_cast<long double>(std::numeric_limits<unsigned long long>::max())))) +
                     " bytes of data, the file has " + std::to_string(avail)));
    }
  }

  std::string_view bytes_;
  const std::string& name_;
  long long header_lines_ = 0;
  long long nv_ = 0;
  double xyz_[3] = {0, 0, 0};
  double uv_[2] = {0, 0};
  std::vector<double> V_, UV_;
  std::vector<int> F_, poly_;
};

}  // namespace

MeshFileContent read_ply_content(std::string_view bytes, const std::string& name) {
  return PlyParser(bytes, name).parse();
}

TriMesh read_ply_bytes(std::string_view bytes, const std::string& name) { return read_ply_content(bytes, name).mesh; }

MeshFileContent read_ply_file(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  return read_ply_content(bytes, path);
}

TriMesh read_ply(const std::string& path) { return read_ply_file(path).mesh; }

}  // namespace unfurl
