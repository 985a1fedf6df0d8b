#pragma once
/// Offscreen OpenGL through Mesa's OSMesa (llvmpipe): a core-profile 3.3+ context rendering into a
/// buffer of its own, for tests and the command line. PLATFORM.md: asking for 3.3 core returns 4.5 on
/// Mesa 22; OSMesa was removed in Mesa 25.1, hence the GlContext interface (an EGL surfaceless backend
/// can take its place).
#include <cstdint>
#include <vector>

#include "render/gl_context.h"

namespace unfurl::render {

/// An OSMesa context with an RGBA8 + 24-bit depth + 8-bit stencil framebuffer of width x height.
/// The constructor makes it current and loads GL with glad; the destructor releases it.
class OsmesaContext final : public GlContext {
 public:
  /// Creates the context (OpenGL 3.3 core or newer). Throws InvalidInput for sizes outside
  /// 1..4096 and GlError if OSMesa cannot create a core-profile context, bind the buffer or load GL.
  OsmesaContext(int width, int height);
  ~OsmesaContext() override;

  void make_current() override;
  int width() const override { return width_; }
  int height() const override { return height_; }
  /// Finishes rendering and returns the default framebuffer, top row first.
  Image read_pixels() const override;

 private:
  struct Handle;  // wraps OSMesaContext so that GL/osmesa.h stays out of this header
  Handle* handle_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> buffer_;  ///< OSMesa's colour buffer, bottom row first
};

}  // namespace unfurl::render
