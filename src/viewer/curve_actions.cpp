#include "curve_actions.h"

#include <cstdio>
#include <exception>

#include "core/curves/ray_pick.h"
#include "render/glm_eigen.h"
#include "scene_ray.h"

namespace unfurl::viewer {

std::optional<SurfacePoint> surface_point_under(const AppState& state, double x, double y, const WindowRect& scene) {
  if (!state.result || !state.result->source->curve_mesh() || !state.source_triangles) return std::nullopt;
  const std::optional<Ray> ray = scene_ray(state.scene, x, y, scene);
  if (!ray) return std::nullopt;
  const std::optional<RayHit> hit = ray_pick(*state.source_triangles, render::to_eigen(ray->origin), render::to_eigen(ray->dir));
  if (!hit) return std::nullopt;
  return hit->hit.point;
}

bool click_curve_point(AppState& state, double x, double y) {
  CurveTool& tool = state.curve_tool;
  const std::optional<SurfacePoint> p = surface_point_under(state, x, y, state.layout.scene);
  if (!p || !state.source_graph) {
    char line[120];
    std::snprintf(line, sizeof line, "curve tool: no surface under (%g, %g)", x, y);
    tool.error = line;
    return false;
  }
  return add_curve_point(tool, *state.source_graph, *p);
}

bool update_curve_preview(AppState& state, std::optional<std::pair<double, double>> cursor, bool moved) {
  CurveTool& tool = state.curve_tool;
  if (!tool.active || !state.source_graph) return false;
  if (!moved && tool.preview_of == tool.serial) return false;
  tool.preview_of = tool.serial;
  const std::optional<SurfacePoint> p =
      cursor ? surface_point_under(state, cursor->first, cursor->second, state.layout.scene) : std::nullopt;
  return preview_curve_point(tool, *state.source_graph, p);
}

bool update_curve_smoothing(AppState& state) {
  CurveTool& tool = state.curve_tool;
  bool applied = false;
  if (std::optional<CurveSmoothingOutcome> o = state.curve_smoother.poll()) applied = apply_curve_smoothing(tool, *o) > 0;
  if (!state.source_graph) return applied;
  CurveSmoothingInput job = stale_curves_job(tool, state.source_graph, state.curve_smoother);
  if (!job.items.empty()) state.curve_smoother.request(std::move(job));
  return applied;
}

bool curve_smoothing_busy(const AppState& state) {
  if (state.curve_smoother.busy()) return true;
  for (const ToolCurve& c : state.curve_tool.curves)
    if (c.pending != 0 || (c.stale && c.smooth && c.jagged.points.size() >= 2)) return true;
  return false;
}

bool cut_along_tool_curves(AppState& state) {
  CurveTool& tool = state.curve_tool;
  if (!state.source_graph || !state.uploaded_source || !state.uploaded_source->curve_mesh()) {
    tool.error = "cut: no surface to cut";
    return false;
  }
  finish_curve(tool);
  smooth_curves(tool, *state.source_graph);
  try {
    state.cuts = tool_curve_set(tool, state.uploaded_source->curve_mesh()->num_vertices());
  } catch (const std::exception& e) {
    tool.error = e.what();
    return false;
  }
  state.cuts_name = "curve tool";
  state.pieces.specs.clear();
  state.selected_piece = -1;
  state.draft = DraftCurve{};
  tool.error.clear();
  tool.message = "cutting along " + std::to_string(state.cuts->curves.size()) + " curve(s) with " + state.method;
  request_flatten(state);
  return true;
}

void uncut(AppState& state) {
  state.cuts.reset();
  state.cuts_name.clear();
  state.curve_tool.message = "uncut";
  request_flatten(state);
}

bool save_curves(AppState& state) {
  CurveTool& tool = state.curve_tool;
  if (!state.uploaded_source || !state.uploaded_source->curve_mesh() || !state.source_graph) {
    tool.error = "save: no surface the curves are on";
    return false;
  }
  smooth_curves(tool, *state.source_graph);
  try {
    save_tool_curves(tool, state.uploaded_source->curve_mesh()->num_vertices(), tool.path);
  } catch (const std::exception& e) {
    tool.error = e.what();
    return false;
  }
  tool.error.clear();
  tool.message = "saved " + std::to_string(tool_curve_set(tool, 0).curves.size()) + " curve(s) to " + tool.path;
  return true;
}

bool load_curves(AppState& state) {
  CurveTool& tool = state.curve_tool;
  if (!state.uploaded_source || !state.uploaded_source->curve_mesh()) {
    tool.error = "load: no surface to load curves onto";
    return false;
  }
  const size_t before = tool.curves.size();
  try {
    load_tool_curves(tool, *state.uploaded_source->curve_mesh(), tool.path);
  } catch (const std::exception& e) {
    tool.error = e.what();
    return false;
  }
  tool.error.clear();
  tool.message = "loaded " + std::to_string(tool.curves.size() - before) + " curve(s) from " + tool.path;
  return true;
}

void sync_curve_tool(AppState& state, const FlattenOutput& out) {
  CurveTool& tool = state.curve_tool;
  if (tool.mesh_path != out.source->curve_key()) {
    CurveTool fresh;
    fresh.active = tool.active;
    fresh.smoothing = tool.smoothing;
    fresh.path = tool.path;
    fresh.mesh_path = out.source->curve_key();
    fresh.serial = tool.serial + 1;
    tool = std::move(fresh);
  }
  if (out.cuts && tool.curves.empty() && out.source->curve_mesh()) {
    try {
      add_loaded_curves(tool, *out.source->curve_mesh(), *out.cuts, out.cuts_name);
    } catch (const std::exception& e) {  // the job cut along them, so they fit: not expected
      tool.error = e.what();
    }
  }
}

std::string describe_cut(const FlattenOutput& out) {
  if (!out.cut) return "";
  const CutSeams& s = out.seams;
  char line[200];
  std::snprintf(line, sizeof line, "cut along %zu curve(s) into %zu piece(s): %d seam edges, %s, %.1f mm",
                out.cut->curve_vertices.size(), out.cut->pieces.size(), s.edges,
                s.open == s.edges ? "all open" : (std::to_string(s.open) + " of them open").c_str(), s.length_mm);
  return line;
}

}  // namespace unfurl::viewer
