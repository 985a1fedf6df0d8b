#include "render/framebuffer.h"

#include <cstdio>
#include <string>

#include "core/error.h"

namespace unfurl::render {

int max_samples() {
  GLint n = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &n);
  return n;
}

Framebuffer::Framebuffer(int width, int height, int samples) : width_(width), height_(height), samples_(samples) {
  if (width < 1 || height < 1 || samples < 0) {
    throw InvalidInput(error_message("Framebuffer", "bad size " + std::to_string(width) + "x" + std::to_string(height) +
                                                        " or samples " + std::to_string(samples)));
  }
  fbo_ = GlFramebuffer::create();
  color_ = GlRenderbuffer::create();
  depth_ = GlRenderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, color_.get());
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, depth_.get());
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLenum error = glGetError();
  if (status != GL_FRAMEBUFFER_COMPLETE || error != GL_NO_ERROR) {
    char code[64];
    std::snprintf(code, sizeof code, "status 0x%04X, error 0x%04X", status, error);
    throw GlError(error_message("Framebuffer(" + std::to_string(width) + "x" + std::to_string(height) + ", " +
                                    std::to_string(samples) + " samples)",
                                std::string("incomplete framebuffer: ") + code));
  }
}

void Framebuffer::resolve_to(const RenderTarget& destination) const {
  if (destination.width != width_ || destination.height != height_) {
    throw InvalidInput(error_message("Framebuffer::resolve_to", "destination is " + std::to_string(destination.width) +
                                                                    "x" + std::to_string(destination.height) +
                                                                    ", framebuffer " + std::to_string(width_) + "x" +
                                                                    std::to_string(height_)));
  }
  const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
  glDisable(GL_SCISSOR_TEST);  // the blit is scissored too
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, destination.framebuffer);
  const int x = destination.x, y = destination.y;
  glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  if (scissor) glEnable(GL_SCISSOR_TEST);
}

}  // namespace unfurl::render
