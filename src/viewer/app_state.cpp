#include "app_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "buffer_update.h"
#include "core/error.h"
#include "curve_actions.h"
#include "core/flatten/registry.h"
#include "core/mesh/topology.h"
#include "export.h"
#include "overlays.h"
#include "pattern_view.h"
#include "picking.h"
#include "render/field_style.h"
#include "render/hud.h"

namespace unfurl::viewer {

namespace {

// What the scene shows as the flattened surface: the pieces, or the Catmull mesh before any piece.
std::vector<render::PlacedMesh> shown_flat(const AppState& state) {
  std::vector<render::PlacedMesh> out;
  // The pattern view shows the pieces where the pattern lays them (pattern_view.h).
  const Flattening* pattern = state.scene.mode == render::ViewMode::pattern && state.pattern.layout &&
                                      state.result && state.pattern.result == state.result_serial
                                  ? &state.pattern.layout->flat
                                  : nullptr;
  for (const auto& p : state.flat_gpu) {
    const ChartPlacement& at = pattern && p->chart >= 0 && p->chart < static_cast<int>(pattern->charts.size())
                                   ? pattern->charts[static_cast<size_t>(p->chart)].placement
                                   : p->held.placement;
    out.push_back({&p->buffers, at.translation, p->chart, at.rotation, at.mirror});
  }
  if (out.empty() && state.catmull_gpu) out.push_back({&*state.catmull_gpu});
  return out;
}

// Normals of the whole source surface when the flattening shares its vertices (every built-in
// surface and mesh file), so pieces shade across seams like the whole; else the flattening's own.
// The source's normals are cached in state.source_normals; the flattening's own are not (its faces
// may change with every result).
MatrixX3d normals_for(AppState& state, const Flattening& flat) {
  const TriMesh& src = state.uploaded_source->catmull;
  const bool shared = src.V.rows() == flat.source_V.rows() && src.V == flat.source_V;
  if (!shared) return render::area_weighted_normals(assembled_mesh(flat));
  if (state.source_normals.rows() != src.V.rows()) state.source_normals = render::area_weighted_normals(src);
  return state.source_normals;
}

render::MeshFields chart_fields(const Chart& c, int k, const MatrixX3d& normals) {
  render::MeshFields f;
  f.piece = Eigen::VectorXi::Constant(c.mesh.num_faces(), k);
  f.vertex_normal.resize(c.mesh.num_vertices(), 3);
  for (size_t i = 0; i < c.source_vertex.size(); ++i)
    f.vertex_normal.row(static_cast<Eigen::Index>(i)) = normals.row(c.source_vertex[i]);
  return f;
}

// Uploads `flat` chart by chart, reusing what the GPU already holds.
void upload_charts(AppState& state, const Flattening& flat, bool reuse) {
  std::vector<HeldChart> held;
  if (reuse)
    for (const auto& p : state.flat_gpu) held.push_back(p->held);
  const std::vector<ChartUpload> plan = plan_chart_uploads(held, flat.charts);
  state.last_upload = describe_uploads(plan, held, flat.charts);
  const MatrixX3d normals = normals_for(state, flat);
  // First everything that can throw (new buffers, checks), so that a failure leaves the shown charts
  // as they were; then the moves, which cannot.
  std::vector<std::unique_ptr<FlatChartGpu>> fresh(flat.charts.size());
  for (size_t k = 0; k < flat.charts.size(); ++k) {
    const Chart& c = flat.charts[k];
    if (c.mesh.num_faces() == 0) continue;
    if (!std::isfinite(c.placement.rotation) || !c.placement.translation.allFinite())
      throw InvalidInput(error_message("viewer", "chart " + std::to_string(k) + " has a non-finite placement"));
    if (plan[k].kind == ChartUpload::Kind::upload) {
      fresh[k] = std::make_unique<FlatChartGpu>(c, chart_fields(c, static_cast<int>(k), normals));
    } else if (plan[k].kind == ChartUpload::Kind::rewrite_uv && !c.mesh.UV.allFinite()) {
      throw InvalidInput(error_message("viewer", "chart " + std::to_string(k) + " has non-finite UVs"));
    }
  }
  std::vector<std::unique_ptr<FlatChartGpu>> next;
  for (size_t k = 0; k < flat.charts.size(); ++k) {
    const Chart& c = flat.charts[k];
    if (c.mesh.num_faces() == 0) continue;
    std::unique_ptr<FlatChartGpu> gpu = plan[k].kind == ChartUpload::Kind::upload
                                            ? std::move(fresh[k])
                                            : std::move(state.flat_gpu[static_cast<size_t>(plan[k].held)]);
    if (plan[k].kind == ChartUpload::Kind::rewrite_uv) {
      try {
        gpu->buffers.update_uv(c.mesh.UV);
      } catch (...) {  // a GL error: drop every chart, so that the next result uploads them afresh
        state.flat_gpu.clear();
        state.seams_gpu.reset();
        throw;
      }
    }
    gpu->held = {c.id, c.faces_id, c.placement};
    gpu->chart = static_cast<int>(k);
    next.push_back(std::move(gpu));
  }
  state.flat_gpu = std::move(next);  // buffers not taken over are freed here
  state.seams_gpu.emplace(render::seam_segments(assembled_mesh(flat)));
}

// Equal up to a relative 1e-9, far below the float the GPU holds (a piece the layout moved gets its
// values back up to the rounding of the move), with NaN equal to NaN (NaN curvature on mesh
// boundaries) and infinities equal to themselves.
bool same_values(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a[i], y = b[i];
    if (std::isnan(x) || std::isnan(y)) {
      if (std::isnan(x) != std::isnan(y)) return false;
      continue;
    }
    if (x == y) continue;  // equal, infinities included
    if (!(std::abs(x - y) <= 1e-9 * std::max({1.0, std::abs(x), std::abs(y)}))) return false;
  }
  return true;
}

}  // namespace

void reset_cameras(AppState& state, int width, int height) {
  const std::vector<render::PlacedMesh> m = shown_flat(state);
  if (m.empty()) return;
  width = std::max(width, 1);
  height = std::max(height, 1);
  const double aspect = static_cast<double>(width) / height;
  const double half_aspect = state.scene.mode == render::ViewMode::split ? 0.5 * aspect : aspect;
  state.scene.camera = render::OrbitCamera::framing(render::bounds(m), std::max(half_aspect, 0.1), -0.9, 0.45);
  state.scene.pattern_camera = render::frame_pattern(state.scene, render::uv_bounds(m), width, height, 0.06);
}

void request_flatten(AppState& state) {
  FlattenInput in;
  if (state.use_mesh) {
    in.mesh_path = state.mesh_path;
    in.mesh_units = state.mesh_units;
    in.cad_grid = state.cad_grid;
    in.join_faces = state.join_faces;
  } else {
    in.surface = state.surface;
  }
  in.reuse = state.result ? state.result->source : nullptr;
  in.method = state.method;
  in.options = state.options;
  in.pieces = state.pieces;
  // A cut belongs to the mesh file or sampled surface it was drawn on: sent while that source is
  // shown (or before the first one, for --cuts), dropped when another is asked for.
  const LoadedSource* shown = state.uploaded_source.get();
  const bool same_source =
      !shown || (state.use_mesh ? !shown->spec && shown->mesh_path == state.mesh_path && shown->mesh_units == state.mesh_units
                                : shown->requested == state.surface);
  if (!same_source) state.cuts.reset();
  in.cuts = state.cuts;
  in.cuts_name = state.cuts_name;
  state.worker.request(std::move(in));
  state.status = "computing";
}

bool apply_worker_result(AppState& state, int width, int height) {
  std::optional<FlattenOutcome> o = state.worker.poll();
  if (!o) return false;
  if (o->cancelled) {
    state.status = "cancelled";
    if (state.result) state.pieces = state.result->list;
    return true;
  }
  if (!o->output) {
    state.error = o->error;
    state.status = "failed";
    if (state.result) {
      // Back to what is shown: drop the edit that failed (a clashing pick, a bad file, a bad parameter).
      const LoadedSource& shown = *state.result->source;
      state.pieces = state.result->list;
      state.use_mesh = !shown.requested.has_value();
      state.use_formula = shown.requested && !shown.requested->formula.empty();
      if (shown.requested) state.surface = *shown.requested;
      if (!shown.mesh_path.empty()) state.mesh_path = shown.mesh_path;
      state.method = state.result->method;
      state.cuts = state.result->cuts;
      state.cuts_name = state.result->cuts_name;
    }
    return true;
  }
  FlattenOutput& out = *o->output;
  try {
    const bool new_source = out.source != state.uploaded_source;
    if (new_source) {
      state.catmull_gpu.emplace(out.source->catmull);
      state.uploaded_source = out.source;
      state.source_normals.resize(0, 3);
      state.hover = HoverState{};
      state.frame_on_next_result = true;
      state.draft = DraftCurve{};
      state.source_graph.reset();
      state.source_triangles.reset();
      if (const TriMesh* m = out.source->curve_mesh()) {  // a mesh file, or a surface's grid mesh
        // The graph shares ownership of the source its mesh pointer points into (aliasing).
        const auto held = std::make_shared<const std::pair<std::shared_ptr<const LoadedSource>, MeshGraph>>(
            out.source, mesh_graph(*m));
        state.source_graph = std::shared_ptr<const MeshGraph>(held, &held->second);
        state.source_triangles.emplace(triangle_grid(*m));
      }
      sync_curve_tool(state, out);
    }
    if (out.flat.piece.size() == 0) {
      state.flat_gpu.clear();
      state.seams_gpu.reset();
      state.last_upload = "no pieces";
    } else {
      upload_charts(state, out.flat, state.result && !new_source);
    }
  } catch (const std::exception& e) {
    state.error = e.what();
    state.status = "failed";
    return true;
  }
  char line[160];
  std::snprintf(line, sizeof line, "%s: %d pieces, %d triangles in %.1f ms", out.flat.method.c_str(),
                out.flat.num_pieces, static_cast<int>(out.flat.piece.size()), out.ms);
  state.status = line;
  if (!out.warning.empty()) state.error = out.warning;
  // Names for saving this result: its source and method, never an existing file.
  const std::string source =
      out.source->mesh_path.empty() ? (out.source->spec ? out.source->spec->name : "surface") : out.source->mesh_path;
  const std::string ex = suggest_output_path(source, out.flat.method, ".gltf");
  const std::string shot = suggest_output_path(source, out.flat.method, ".png");
  state.export_path = follow_suggestion(state.export_path, state.export_suggestion, ex);
  state.screenshot_path = follow_suggestion(state.screenshot_path, state.screenshot_suggestion, shot);
  state.export_suggestion = ex;
  state.screenshot_suggestion = shot;
  const std::string pat = suggest_output_path(source, out.flat.method + "_pattern", ".svg");
  state.pattern.path = follow_suggestion(state.pattern.path, state.pattern.suggestion, pat);
  state.pattern.suggestion = pat;
  state.heat_dirty = true;
  ++state.result_serial;
  if (state.selected_piece >= static_cast<int>(out.flat.charts.size())) state.selected_piece = -1;
  state.result = std::move(out);
  if (state.frame_on_next_result) {
    reset_cameras(state, width, height);
    if (state.fixed_square > 0) {
      state.scene.texture.square = state.fixed_square;
    } else if (const std::vector<render::PlacedMesh> m = shown_flat(state); !m.empty()) {
      state.scene.texture.square = render::default_square(render::bounds(m).sizes().maxCoeff());
    }
    state.frame_on_next_result = false;
  }
  return true;
}

void prepare_scene(AppState& state) {
  render::Scene& s = state.scene;
  prepare_pattern_lines(state);
  s.catmull = state.catmull_gpu ? &*state.catmull_gpu : nullptr;
  s.flat = shown_flat(state);
  s.seams = (state.show_seams && state.seams_gpu) ? &*state.seams_gpu : nullptr;
  s.catmull_square = s.texture.square;
  s.texture.image = state.image ? &*state.image : nullptr;
  if (state.result) {
    s.catmull_label = state.result->source->catmull_label;
    s.flat_label = !state.flat_gpu.empty() ? state.result->flat.method : "no piece yet";
  }
  // The highlighted curve: the one under the cursor, else the selected piece's initial curve.
  std::optional<InitialCurve> want = state.hover.curve;
  if (!want && state.result && state.selected_piece >= 0 &&
      state.selected_piece < static_cast<int>(state.result->flat.charts.size())) {
    const ChartCurve& c = state.result->flat.charts[static_cast<size_t>(state.selected_piece)].figures.initial_curve;
    if (const auto* iso = std::get_if<InitialCurve>(&c)) want = *iso;
  }
  const bool same = want && state.hover.shown && *want == *state.hover.shown;
  if (!want) {
    state.highlight_gpu.reset();
    state.hover.shown.reset();
  } else if (!same && state.result && state.result->source->grid) {
    state.highlight_gpu.emplace(curve_segments(*state.result->source->grid, *want));
    state.hover.shown = want;
  }
  s.highlight = state.highlight_gpu ? &*state.highlight_gpu : nullptr;
  prepare_overlays(state);

  if (state.flat_gpu.empty() || !state.result || !state.heat_dirty) return;
  state.heat_dirty = false;
  const LoadedSource& src = *state.result->source;
  const HeatValues h =
      compute_heat_field(state.heat_field, state.result->flat, src.grid ? &*src.grid : nullptr, src.surface.get());
  // Each chart gets its rows of the field (its source vertices, or its run of the whole mesh's
  // faces), uploaded only when they differ from what it holds.
  const std::vector<Chart>& charts = state.result->flat.charts;
  std::vector<Eigen::Index> first_face(charts.size() + 1, 0);
  for (size_t k = 0; k < charts.size(); ++k) first_face[k + 1] = first_face[k] + charts[k].mesh.num_faces();
  int rewritten = 0;
  for (const auto& p : state.flat_gpu) {
    const Chart& c = charts[static_cast<size_t>(p->chart)];
    Eigen::VectorXd v;
    if (h.per_vertex) {
      v.resize(static_cast<Eigen::Index>(c.source_vertex.size()));
      for (size_t i = 0; i < c.source_vertex.size(); ++i)
        v[static_cast<Eigen::Index>(i)] = h.values[c.source_vertex[i]];
    } else {
      v = h.values.segment(first_face[static_cast<size_t>(p->chart)], c.mesh.num_faces());
    }
    const Eigen::VectorXd& has = h.per_vertex ? p->buffers.vertex_scalar() : p->buffers.face_scalar();
    if (same_values(v, has)) continue;
    ++rewritten;
    if (h.per_vertex) {
      p->buffers.update_vertex_scalar(0, v);
    } else {
      p->buffers.update_face_scalar(0, v);
    }
  }
  state.last_heat_upload = std::to_string(rewritten) + " of " + std::to_string(state.flat_gpu.size()) + " pieces";
  s.heat.location = h.per_vertex ? render::ScalarLocation::vertex : render::ScalarLocation::face;
  render::apply_field_style(*h.info, s.heat);  // categorical fields keep their range; others follow the panel
}

void open_mesh_file(AppState& state, const std::string& path) {
  state.use_mesh = true;
  state.use_formula = false;
  state.mesh_path = path;
  state.pieces.specs.clear();
  state.selected_piece = -1;
  state.draft = DraftCurve{};
  state.cuts.reset();  // curves drawn on the last mesh (the tool forgets them with the new source)
  if (!find_method(state.method).meshes) state.method = "catmull";
  request_flatten(state);
}

namespace {

// True when the method grows pieces around picked curves; else false with state.error set.
bool method_takes_picks(AppState& state) {
  const MethodInfo& m = find_method(state.method);
  if (m.pieces && (!state.use_mesh || m.meshes)) return true;
  std::string list;
  for (const MethodInfo& other : flatten_methods())
    if (other.pieces && (!state.use_mesh || other.meshes)) list += (list.empty() ? "" : ", ") + other.name;
  state.error = state.method + ": picking a curve needs a piecewise method (" + list + ")";
  return false;
}

}  // namespace

bool pick_mesh_curve(AppState& state, const MeshCurve& curve) {
  if (!method_takes_picks(state)) return false;
  if (state.source_graph) {
    try {
      resolve_mesh_curve(*state.source_graph, curve);  // refused here, before the worker runs
    } catch (const std::exception& e) {
      state.error = e.what();
      return false;
    }
  }
  const int k = add_piece(state.pieces, curve, state.pieces.auto_grow);
  if (k < 0) {
    state.error = describe_mesh_curve(curve) + ": already picked";
    return false;
  }
  state.selected_piece = k;
  request_flatten(state);
  return true;
}

bool finish_draft(AppState& state) {
  if (state.draft.vertices.size() < 2) {
    state.error = "a curve needs two or more picked points";
    return false;
  }
  if (!pick_mesh_curve(state, draft_mesh_curve(state.draft))) return false;
  state.draft = DraftCurve{};
  return true;
}

bool click_mesh_vertex(AppState& state, int v) {
  if (!method_takes_picks(state)) return false;
  const DraftStep step = click_vertex(state.draft, v);
  if (step == DraftStep::finished || step == DraftStep::closed) {
    if (finish_draft(state)) return true;
    if (step == DraftStep::closed) state.draft.vertices.pop_back();  // refused: back to the open draft
    return false;
  }
  return true;
}

bool pick_curve(AppState& state, const InitialCurve& curve) {
  if (!method_takes_picks(state)) return false;
  const int k = add_piece(state.pieces, curve, state.pieces.auto_grow);
  if (k < 0) {
    state.error = describe_curve(curve) + ": already picked";
    return false;
  }
  state.selected_piece = k;
  request_flatten(state);
  return true;
}

}  // namespace unfurl::viewer
