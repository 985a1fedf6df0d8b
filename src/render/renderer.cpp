#include "render/renderer.h"

#include <algorithm>

namespace unfurl::render {

Renderer::Renderer(const RendererOptions& options)
    : samples_(std::min(std::max(options.msaa_samples, 0), max_samples())),
      mesh_program_(ShaderProgram::from_embedded({"mesh.vert", "mesh.frag"})),
      line_program_(ShaderProgram::from_embedded({"line.vert", "line.geom", "line.frag"})),
      colormaps_{ColormapTexture(ColormapKind::viridis), ColormapTexture(ColormapKind::turbo),
                 ColormapTexture(ColormapKind::diverging)} {
  if (samples_ <= 1) samples_ = 0;
}

Framebuffer* Renderer::msaa_framebuffer(int width, int height) {
  if (samples_ <= 1) return nullptr;
  if (!msaa_ || msaa_->width() != width || msaa_->height() != height) {
    msaa_.reset();
    msaa_.emplace(width, height, samples_);
  }
  return &*msaa_;
}

}  // namespace unfurl::render
