#include "render/osmesa_context.h"

// glad must come before any other GL header; GL/osmesa.h then reuses its types.
#include <glad/gl.h>
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <string>

#include "core/error.h"

namespace unfurl::render {

struct OsmesaContext::Handle {
  OSMesaContext ctx = nullptr;
};

OsmesaContext::OsmesaContext(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 4096 || height > 4096) {
    throw InvalidInput(error_message(
        "OsmesaContext", "size " + std::to_string(width) + "x" + std::to_string(height) + " outside 1..4096"));
  }
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) throw GlError(error_message("OsmesaContext", "OSMesaCreateContextAttribs(core 3.3) failed"));
  handle_ = new Handle{ctx};
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  try {
    make_current();
    if (gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)) == 0) {
      throw GlError(error_message("OsmesaContext", "gladLoadGL failed"));
    }
    if (!GLAD_GL_VERSION_3_3) {
      throw GlError(error_message("OsmesaContext", "OpenGL 3.3 core not available"));
    }
  } catch (...) {
    OSMesaDestroyContext(handle_->ctx);
    delete handle_;
    handle_ = nullptr;
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  if (!handle_) return;
  if (OSMesaGetCurrentContext() == handle_->ctx) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(handle_->ctx);
  delete handle_;
}

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(handle_->ctx, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw GlError(error_message("OsmesaContext", "OSMesaMakeCurrent failed"));
  }
}

Image OsmesaContext::read_pixels() const {
  glFinish();
  return read_framebuffer(0, 0, 0, width_, height_);
}

}  // namespace unfurl::render
