#pragma once
/// Ownership of GL object names: a move-only handle that deletes its name with the matching
/// glDelete* call, so that classes holding GL objects get correct (defaulted) moves and destructors.
#include <glad/gl.h>

#include <utility>

namespace unfurl::render {

/// The kinds of GL object a GlName can own; each has its own create and delete calls.
enum class GlKind { buffer, vertex_array, texture, framebuffer, renderbuffer, program, shader };

/// Deletes `name` (nonzero) with the glDelete* call of `kind`. Needs the context that made it current.
void delete_gl_name(GlKind kind, GLuint name);

/// A new name from glGen* (buffer, vertex array, texture, framebuffer, renderbuffer) or
/// glCreateProgram (program). Throws InvalidInput for GlKind::shader (use glCreateShader, which needs
/// a stage). Needs a current context; returns 0 where GL fails to make one.
GLuint create_gl_name(GlKind kind);

/// Owns one GL object name of kind `Kind` (0: none) and deletes it when destroyed or replaced.
/// Move-only; a moved-from handle holds 0. The context that made the name must be current when the
/// handle lets go of it.
template <GlKind Kind>
class GlName {
 public:
  GlName() = default;
  /// Takes ownership of `name` (0 allowed).
  explicit GlName(GLuint name) noexcept : name_(name) {}
  GlName(GlName&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) reset(std::exchange(other.name_, 0));
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  ~GlName() { reset(); }

  /// A handle owning a fresh name (see create_gl_name).
  static GlName create() { return GlName(create_gl_name(Kind)); }

  /// The owned name, 0 if none.
  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  /// Deletes the owned name (if any) and takes ownership of `name`.
  void reset(GLuint name = 0) noexcept {
    if (name_ != 0) delete_gl_name(Kind, name_);
    name_ = name;
  }

 private:
  GLuint name_ = 0;
};

using GlBuffer = GlName<GlKind::buffer>;
using GlVertexArray = GlName<GlKind::vertex_array>;
using GlTexture = GlName<GlKind::texture>;
using GlFramebuffer = GlName<GlKind::framebuffer>;
using GlRenderbuffer = GlName<GlKind::renderbuffer>;
using GlProgram = GlName<GlKind::program>;
using GlShader = GlName<GlKind::shader>;

}  // namespace unfurl::render
