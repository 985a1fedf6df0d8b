#pragma once
/// The GPU resources that render_scene (scene.h) draws with: shader programs, colour-map textures,
/// the heads-up-display renderer and a multisampled framebuffer. Create one per context, after the
/// context is current; everything it owns is released with it.
#include <array>
#include <memory>
#include <optional>

#include "render/colormap.h"
#include "render/framebuffer.h"
#include "render/hud.h"
#include "render/shader_program.h"

namespace unfurl::render {

struct RendererOptions {
  /// Samples per pixel for antialiasing; clamped to GL_MAX_SAMPLES; 0 or 1 draws straight into the
  /// target without a multisampled framebuffer.
  int msaa_samples = 4;
};

/// Programs and textures for render_scene. Not copyable.
class Renderer {
 public:
  /// Compiles the embedded shaders (mesh, line, overlay) and uploads the colour maps and the font.
  /// Throws GlError (with the GLSL log) if a shader does not compile.
  explicit Renderer(const RendererOptions& options = {});
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Samples per pixel actually used (after clamping to GL_MAX_SAMPLES); <= 1 means none.
  int msaa_samples() const { return samples_; }
  const ShaderProgram& mesh_program() const { return mesh_program_; }
  const ShaderProgram& line_program() const { return line_program_; }
  HudRenderer& hud() { return hud_; }
  const ColormapTexture& colormap(ColormapKind kind) const { return colormaps_[static_cast<int>(kind)]; }
  /// The multisampled framebuffer, (re)created at width x height when its size differs; nullptr
  /// when multisampling is off.
  Framebuffer* msaa_framebuffer(int width, int height);

 private:
  int samples_ = 0;
  ShaderProgram mesh_program_;
  ShaderProgram line_program_;
  HudRenderer hud_;
  std::array<ColormapTexture, 3> colormaps_;
  std::optional<Framebuffer> msaa_;
};

}  // namespace unfurl::render
