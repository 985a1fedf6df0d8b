#pragma once
/// The OpenGL context the renderer draws with, behind a small interface with two backends:
/// OsmesaContext (offscreen, tests and command line, osmesa_context.h) and the viewer's GLFW window
/// (src/viewer/glfw_context.h). The renderer never creates a window; it draws into whatever
/// framebuffer the current context's target() names (DESIGN.md, convention 7).
#include <glad/gl.h>

#include <string>

#include "render/image.h"

namespace unfurl::render {

/// A framebuffer region to draw into: the framebuffer object (0 = the context's default framebuffer),
/// the region's size in pixels and its bottom-left corner (x, y) in the framebuffer (GL's convention,
/// y up; default 0, 0). render_scene covers exactly the region and leaves the rest of the framebuffer
/// as it was; the region must lie inside the framebuffer.
struct RenderTarget {
  GLuint framebuffer = 0;
  int width = 0;
  int height = 0;
  int x = 0;
  int y = 0;
};

/// Strings that identify the OpenGL implementation (used to key golden images to a renderer).
struct GlInfo {
  std::string vendor;
  std::string renderer;      ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;       ///< GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string glsl_version;  ///< GL_SHADING_LANGUAGE_VERSION
};

/// An OpenGL 3.3+ core-profile context with a default framebuffer of a known size, whose functions
/// have been loaded with glad. Not copyable; one per window or offscreen buffer.
class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current on the calling thread. Throws GlError if that fails.
  virtual void make_current() = 0;
  /// Size of the default framebuffer in pixels.
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// Reads the default framebuffer back as an RGBA8 image, top row first (GL is bottom-up; rows are
  /// flipped here). The context must be current.
  virtual Image read_pixels() const = 0;

  /// The whole default framebuffer as a render target.
  RenderTarget target() const { return RenderTarget{0, width(), height()}; }
};

/// Vendor, renderer and version strings of the current context.
GlInfo gl_info();

/// Throws GlError naming `where` and the GL error code if glGetError reports one (the error flags are
/// cleared). Use after a group of calls, not inside per-frame loops.
void check_gl_error(const std::string& where);

/// Reads a framebuffer region (x, y from the bottom left, GL's convention) as RGBA8, top row first.
/// `framebuffer` is bound for reading for the call and GL_READ_FRAMEBUFFER is restored to 0.
Image read_framebuffer(GLuint framebuffer, int x, int y, int width, int height);

}  // namespace unfurl::render
