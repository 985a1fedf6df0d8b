#pragma once
/// An offscreen framebuffer object (RGBA8 colour + 24/8 depth-stencil renderbuffers), multisampled or
/// not. render_scene draws into a multisampled one and resolves it into the target (OSMesa has no
/// multisampled default framebuffer).
#include <glad/gl.h>

#include "render/gl_context.h"
#include "render/gl_name.h"

namespace unfurl::render {

/// A width x height framebuffer with `samples` samples per pixel (0 or 1: single-sampled).
/// Needs a current context; move-only.
class Framebuffer {
 public:
  /// Throws InvalidInput for sizes < 1 or samples < 0, GlError if the framebuffer is incomplete
  /// (samples above GL_MAX_SAMPLES included).
  Framebuffer(int width, int height, int samples);

  GLuint id() const { return fbo_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  RenderTarget target() const { return RenderTarget{fbo_.get(), width_, height_}; }

  /// Copies (and for a multisampled buffer resolves) the colour buffer into the region of
  /// `destination` (its x, y, width, height), which must have this framebuffer's size; throws
  /// InvalidInput otherwise. The scissor test is off during the copy and restored afterwards.
  /// Leaves `destination` bound as GL_DRAW_FRAMEBUFFER.
  void resolve_to(const RenderTarget& destination) const;

 private:
  GlFramebuffer fbo_;
  GlRenderbuffer color_;
  GlRenderbuffer depth_;
  int width_ = 0;
  int height_ = 0;
  int samples_ = 0;
};

/// GL_MAX_SAMPLES of the current context.
int max_samples();

}  // namespace unfurl::render
