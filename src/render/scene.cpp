#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <glm/mat2x2.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <string>
#include <utility>

#include "core/error.h"
#include "render/glm_eigen.h"
#include "render/hud.h"

namespace unfurl::render {

namespace {

// A viewport inside the target, in GL's convention (x, y of the bottom-left corner).
struct Viewport {
  int x = 0;
  int y = 0;
  int width = 1;
  int height = 1;
  double aspect() const { return static_cast<double>(width) / std::max(height, 1); }
};

const MeshBuffers& require_mesh(const MeshBuffers* mesh, const char* role, ViewMode mode) {
  if (!mesh) {
    throw InvalidInput(
        error_message("render_scene", std::string("view '") + view_mode_name(mode) + "' needs Scene::" + role));
  }
  return *mesh;
}

// The placement of a mesh's UVs as the shaders take it: the rotation (column-major) and the offset.
std::pair<glm::mat2, glm::vec2> uv_placement(const PlacedMesh& m) {
  const Eigen::Matrix2d R = uv_placement_matrix(m);
  return {glm::mat2(glm::dmat2(R(0, 0), R(1, 0), R(0, 1), R(1, 1))), glm::vec2(to_glm(m.uv_offset))};
}

const std::vector<PlacedMesh>& require_flat(const std::vector<PlacedMesh>& flat, ViewMode mode) {
  if (flat.empty()) require_mesh(nullptr, "flat", mode);
  for (const PlacedMesh& m : flat) {
    require_mesh(m.mesh, "flat", mode);
    if (!m.uv_offset.allFinite() || !std::isfinite(m.uv_rotation)) {
      throw InvalidInput(error_message("render_scene", "Scene::flat has a non-finite uv_offset or uv_rotation"));
    }
  }
  return flat;
}

Eigen::Vector3f ink_for(const Eigen::Vector3f& background) {
  const float luma = 0.2126f * background.x() + 0.7152f * background.y() + 0.0722f * background.z();
  return luma > 0.5f ? Eigen::Vector3f(0.08f, 0.08f, 0.1f) : Eigen::Vector3f(0.95f, 0.95f, 0.95f);
}

// How the surface of some meshes is coloured in one viewport.
struct SurfacePass {
  const std::vector<PlacedMesh>* meshes = nullptr;
  glm::mat4 model_view{1.0f};
  glm::mat4 projection{1.0f};
  bool layout_2d = false;
  bool heat = false;
  double square = 10.0;
};

void draw_surface(Renderer& renderer, const Scene& scene, const SurfacePass& pass) {
  const ShaderProgram& p = renderer.mesh_program();
  p.use();
  p.set("u_model_view", pass.model_view);
  p.set("u_projection", pass.projection);
  p.set("u_layout_2d", pass.layout_2d ? 1 : 0);
  p.set("u_color_source", pass.heat ? 1 : 0);

  const TextureStyle& t = scene.texture;
  int kind = 0;
  switch (t.kind) {
    case TextureKind::plain:
      kind = 0;
      break;
    case TextureKind::checker:
      kind = 1;
      break;
    case TextureKind::stripes:
      kind = 2;
      break;
    case TextureKind::grid:
      kind = 3;
      break;
    case TextureKind::image:
      kind = 4;
      break;
  }
  if (!pass.heat && t.kind == TextureKind::image && !t.image) {
    throw InvalidInput(error_message("render_scene", "TextureKind::image without TextureStyle::image"));
  }
  if (!(pass.square > 0.0) || !std::isfinite(pass.square)) {
    throw InvalidInput(
        error_message("render_scene", "texture square must be positive, got " + std::to_string(pass.square)));
  }
  p.set("u_texture_kind", kind);
  p.set("u_square", static_cast<float>(pass.square));
  p.set("u_grid_line", std::clamp(t.grid_line, 0.0f, 1.0f));
  p.set("u_color_a", t.color_a);
  p.set("u_color_b", t.color_b);
  p.set("u_image", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, (t.kind == TextureKind::image && t.image) ? t.image->id() : 0);

  const HeatStyle& h = scene.heat;
  p.set("u_scalar_location", h.location == ScalarLocation::vertex ? 0 : 1);
  if (pass.heat) {
    const FieldRange r = heat_range(*pass.meshes, h);
    p.set("u_range", glm::vec2(static_cast<float>(r.min), static_cast<float>(r.max)));
  }
  const ColormapTexture& cmap = renderer.colormap(h.colormap);
  p.set("u_colormap", 1);
  p.set("u_colormap_size", cmap.size());
  p.set("u_nan_color", h.nan_color);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_1D, cmap.id());
  glActiveTexture(GL_TEXTURE0);

  const SurfaceStyle& s = scene.surface;
  p.set("u_piece_tint", s.color_pieces ? 1 : 0);
  p.set("u_lighting", (s.lighting && !pass.layout_2d) ? 1 : 0);
  p.set("u_flat_shading", s.flat_shading ? 1 : 0);
  p.set("u_wireframe", s.wireframe ? 1 : 0);
  p.set("u_wire_width", std::max(s.wire_width, 0.0f));
  p.set("u_wire_color", s.wire_color);
  for (const PlacedMesh& m : *pass.meshes) {
    p.set("u_uv_rotation", uv_placement(m).first);
    p.set("u_uv_offset", uv_placement(m).second);
    p.set("u_piece", m.piece);
    m.mesh->draw();
  }
}

void draw_lines(Renderer& renderer, const LineBuffers& lines, const glm::mat4& model_view, const glm::mat4& projection,
                const Viewport& vp, const Eigen::Vector3f& color, float width, float depth_bias) {
  if (lines.num_segments() == 0) return;
  const ShaderProgram& p = renderer.line_program();
  p.use();
  p.set("u_model_view", model_view);
  p.set("u_projection", projection);
  p.set("u_depth_bias", depth_bias);
  p.set("u_viewport_size", glm::vec2(static_cast<float>(vp.width), static_cast<float>(vp.height)));
  p.set("u_width", std::max(width, 0.5f));
  p.set("u_color", color);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  lines.draw();
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

// One 3D view of `meshes` in `vp`, with seams.
void draw_3d(Renderer& renderer, const Scene& scene, const std::vector<PlacedMesh>& meshes, const Viewport& vp,
             bool heat, double square) {
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  SurfacePass pass;
  pass.meshes = &meshes;
  pass.model_view = scene.camera.view_matrix();
  pass.projection = scene.camera.projection_matrix(vp.aspect());
  pass.heat = heat;
  pass.square = square;
  draw_surface(renderer, scene, pass);
  if (scene.seams) {
    draw_lines(renderer, *scene.seams, pass.model_view, pass.projection, vp, scene.lines.seam_color,
               scene.lines.seam_width, 2e-3f);
  }
  if (scene.highlight) {
    draw_lines(renderer, *scene.highlight, pass.model_view, pass.projection, vp, scene.lines.highlight_color,
               scene.lines.highlight_width, 3e-3f);
  }
  for (const LineOverlay& o : scene.overlays)
    if (o.lines) draw_lines(renderer, *o.lines, pass.model_view, pass.projection, vp, o.color, o.width, 3e-3f);
}

void add_heat_legend(HudBatch& hud, const Scene& scene, const Viewport& vp) {
  if (!scene.heat.legend) return;
  const FieldRange r = heat_range(scene.flat, scene.heat);
  LegendSpec spec;
  spec.title = scene.heat.title;
  spec.min = r.min;
  spec.max = r.max;
  spec.below = r.below;
  spec.above = r.above;
  spec.ticks = scene.heat.legend_ticks;
  for (const FieldClass& c : scene.heat.classes) spec.classes.push_back({(c.value - r.min) / (r.max - r.min), c.name});
  add_legend(hud, spec, vp.width, vp.height, ink_for(scene.background), scene.background);
}

}  // namespace

const char* view_mode_name(ViewMode mode) {
  switch (mode) {
    case ViewMode::catmull:
      return "catmull";
    case ViewMode::flat:
      return "flat";
    case ViewMode::split:
      return "split";
    case ViewMode::pattern:
      return "pattern";
    case ViewMode::heat:
      return "heat";
  }
  return "flat";
}

PatternCamera frame_pattern(const Scene& scene, const Eigen::AlignedBox2d& box, int width, int height, double margin) {
  double right = 0, bottom = 0;
  if (scene.pattern_heat && scene.heat.legend) {
    LegendSpec spec;  // the numbers are not known before the field is uploaded: legend_width allows for them
    spec.title = scene.heat.title;
    spec.ticks = scene.heat.legend_ticks;
    spec.above = spec.below = 0.5;  // room for the notes of a clipped range
    for (const FieldClass& c : scene.heat.classes) spec.classes.push_back({0.0, c.name});
    right = legend_width(spec, height);
  }
  if (scene.scale_bar) bottom = scale_bar_height(height);
  return PatternCamera::framing(box, width, height, right, bottom, margin);
}

FieldRange heat_range(const MeshBuffers& mesh, const HeatStyle& heat) { return heat_range({PlacedMesh{&mesh}}, heat); }

FieldRange heat_range(const std::vector<PlacedMesh>& meshes, const HeatStyle& heat) {
  const bool vertex = heat.location == ScalarLocation::vertex;
  if (meshes.empty()) throw InvalidInput(error_message("heat map", "no mesh to colour"));
  Eigen::Index n = 0;
  for (const PlacedMesh& m : meshes) {
    if (!m.mesh || (vertex ? !m.mesh->has_vertex_scalar() : !m.mesh->has_face_scalar())) {
      throw InvalidInput(error_message(
          "heat map", std::string("the mesh has no per-") + (vertex ? "vertex" : "face") + " scalar field"));
    }
    n += (vertex ? m.mesh->vertex_scalar() : m.mesh->face_scalar()).size();
  }
  if (!heat.auto_range && !(heat.min < heat.max)) {
    throw InvalidInput(error_message("heat map", "fixed range needs min < max, got [" + std::to_string(heat.min) +
                                                     ", " + std::to_string(heat.max) + "]"));
  }
  // Values and their share of the surface, over all meshes.
  Eigen::VectorXd values(n), weights(n);
  Eigen::Index at = 0;
  for (const PlacedMesh& m : meshes) {
    const Eigen::VectorXd& v = vertex ? m.mesh->vertex_scalar() : m.mesh->face_scalar();
    values.segment(at, v.size()) = v;
    weights.segment(at, v.size()) = vertex ? m.mesh->vertex_weights() : m.mesh->face_weights();
    at += v.size();
  }
  return heat.auto_range ? robust_range(values, weights, heat.rule) : clip_shares(values, weights, heat.min, heat.max);
}

void render_scene(Renderer& renderer, const Scene& scene, const RenderTarget& target) {
  if (target.width < 1 || target.height < 1) {
    throw InvalidInput(error_message(
        "render_scene", "target size " + std::to_string(target.width) + "x" + std::to_string(target.height)));
  }
  // Check the inputs before touching GL state.
  switch (scene.mode) {
    case ViewMode::catmull:
      require_mesh(scene.catmull, "catmull", scene.mode);
      break;
    case ViewMode::split:
      require_mesh(scene.catmull, "catmull", scene.mode);
      require_flat(scene.flat, scene.mode);
      break;
    case ViewMode::heat:
      heat_range(require_flat(scene.flat, scene.mode), scene.heat);
      break;
    case ViewMode::pattern:
      if (scene.pattern_heat) {
        heat_range(require_flat(scene.flat, scene.mode), scene.heat);
      } else {
        require_flat(scene.flat, scene.mode);
      }
      break;
    case ViewMode::flat:
      require_flat(scene.flat, scene.mode);
      break;
  }

  if (target.x < 0 || target.y < 0) {
    throw InvalidInput(error_message(
        "render_scene", "target origin " + std::to_string(target.x) + "," + std::to_string(target.y) + " is negative"));
  }

  // The multisampled framebuffer has the region's size and is drawn at its origin, then resolved into
  // the region; without it, everything is drawn straight into the region of the target.
  Framebuffer* msaa = renderer.msaa_framebuffer(target.width, target.height);
  const int ox = msaa ? 0 : target.x;
  const int oy = msaa ? 0 : target.y;
  const Viewport full{ox, oy, target.width, target.height};
  glBindFramebuffer(GL_FRAMEBUFFER, msaa ? msaa->id() : target.framebuffer);
  glViewport(full.x, full.y, full.width, full.height);
  glEnable(GL_SCISSOR_TEST);  // clear (and draw) only the region
  glScissor(full.x, full.y, full.width, full.height);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(scene.background.x(), scene.background.y(), scene.background.z(), 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const Eigen::Vector3f ink = ink_for(scene.background);
  const Eigen::Vector4f ink4(ink.x(), ink.y(), ink.z(), 1.0f);
  HudBatch hud;
  const int text_scale = hud_text_scale(target.height);

  switch (scene.mode) {
    case ViewMode::catmull:
      draw_3d(renderer, scene, {PlacedMesh{scene.catmull}}, full, false, scene.catmull_square);
      break;
    case ViewMode::flat:
      draw_3d(renderer, scene, scene.flat, full, false, scene.texture.square);
      break;
    case ViewMode::heat:
      draw_3d(renderer, scene, scene.flat, full, true, scene.texture.square);
      add_heat_legend(hud, scene, full);
      break;
    case ViewMode::split: {
      const int left_w = target.width / 2;
      const Viewport left{full.x, full.y, left_w, target.height};
      const Viewport right{full.x + left_w, full.y, target.width - left_w, target.height};
      draw_3d(renderer, scene, {PlacedMesh{scene.catmull}}, left, false, scene.catmull_square);
      draw_3d(renderer, scene, scene.flat, right, false, scene.texture.square);
      glViewport(full.x, full.y, full.width, full.height);
      hud.rect(static_cast<float>(left_w - text_scale), 0.0f, static_cast<float>(text_scale),
               static_cast<float>(target.height), ink4);
      if (scene.labels) {
        const float m = 6.0f * text_scale;
        hud.text(m, m, scene.catmull_label, text_scale, ink4);
        hud.text(static_cast<float>(left_w) + m, m, scene.flat_label, text_scale, ink4);
      }
      break;
    }
    case ViewMode::pattern: {
      glViewport(full.x, full.y, full.width, full.height);
      glDisable(GL_DEPTH_TEST);  // the layout is planar: draw order decides overlaps
      SurfacePass pass;
      pass.meshes = &scene.flat;
      pass.projection = scene.pattern_camera.matrix(full.aspect());
      pass.layout_2d = true;
      pass.heat = scene.pattern_heat;
      pass.square = scene.texture.square;
      draw_surface(renderer, scene, pass);
      if (scene.pattern_outline) {
        for (const PlacedMesh& m : scene.flat) {
          // The outline's (u, v, 0) placed as the shader places the surface: rotated, then moved.
          const auto [R, offset] = uv_placement(m);
          glm::mat4 shift{1.0f};
          shift[0][0] = R[0][0];
          shift[0][1] = R[0][1];
          shift[1][0] = R[1][0];
          shift[1][1] = R[1][1];
          shift[3][0] = offset.x;
          shift[3][1] = offset.y;
          draw_lines(renderer, m.mesh->uv_outline(), shift, pass.projection, full, scene.lines.outline_color,
                     scene.lines.outline_width, 0.0f);
        }
      }
      for (const LineOverlay& o : scene.pattern_overlays)
        if (o.lines) draw_lines(renderer, *o.lines, glm::mat4{1.0f}, pass.projection, full, o.color, o.width, 0.0f);
      glEnable(GL_DEPTH_TEST);
      if (scene.scale_bar)
        add_scale_bar(hud, scene.pattern_camera.mm_per_pixel(full.height), full.width, full.height, ink);
      if (scene.pattern_heat) add_heat_legend(hud, scene, full);
      break;
    }
  }

  // HUD quads are in pixels of the region (top-left origin), mapped through its viewport.
  glViewport(full.x, full.y, full.width, full.height);
  renderer.hud().draw(hud, renderer.colormap(scene.heat.colormap), target.width, target.height);
  glDisable(GL_SCISSOR_TEST);

  if (msaa) msaa->resolve_to(target);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glUseProgram(0);
  check_gl_error(std::string("render_scene(") + view_mode_name(scene.mode) + ")");
}

Image render_to_image(GlContext& context, Renderer& renderer, const Scene& scene) {
  context.make_current();
  render_scene(renderer, scene, context.target());
  return context.read_pixels();
}

}  // namespace unfurl::render
