#include "app_state.h"

#include <algorithm>
#include <cstdio>

#include "buffer_update.h"
#include "core/flatten/methods.h"
#include "core/mesh/topology.h"
#include "picking.h"
#include "render/hud.h"

namespace unfurl::viewer {

namespace {

// About 12 squares across the largest side of the surface, rounded to a nice length (mm).
double nice_square(const Eigen::AlignedBox3d& box) {
  const double extent = box.sizes().maxCoeff();
  const double s = render::nice_length(extent / 12.0);
  return s > 0.0 ? s : 1.0;
}

std::vector<render::Segment3> seam_segments(const TriMesh& m) {
  std::vector<render::Segment3> s;
  const MatrixX2i E = seam_edges(m);
  for (Eigen::Index e = 0; e < E.rows(); ++e) s.push_back({m.V.row(E(e, 0)).transpose(), m.V.row(E(e, 1)).transpose()});
  return s;
}

const render::MeshBuffers* shown_flat(const AppState& state) {
  if (state.flat_gpu) return &*state.flat_gpu;
  return state.catmull_gpu ? &*state.catmull_gpu : nullptr;
}

void upload_full(AppState& state, const Flattening& flat) {
  render::MeshFields fields;
  fields.piece = flat.piece;
  state.flat_gpu.emplace(flat.mesh, fields);
  state.seams_gpu.emplace(seam_segments(flat.mesh));
  state.last_upload = "full upload (" + std::to_string(flat.mesh.num_faces()) + " faces)";
}

}  // namespace

void reset_cameras(AppState& state, double aspect) {
  const render::MeshBuffers* m = shown_flat(state);
  if (!m) return;
  const double half_aspect = state.scene.mode == render::ViewMode::split ? 0.5 * aspect : aspect;
  state.scene.camera = render::OrbitCamera::framing(m->bounds(), std::max(half_aspect, 0.1), -0.9, 0.45);
  state.scene.pattern_camera = render::PatternCamera::framing(m->uv_bounds(), std::max(aspect, 0.1), 0.06);
}

void request_flatten(AppState& state) {
  FlattenInput in;
  if (state.use_mesh) {
    in.mesh_path = state.mesh_path;
  } else {
    in.surface = state.surface;
  }
  in.reuse = state.result ? state.result->source : nullptr;
  in.method = state.method;
  in.relax = state.relax;
  in.pieces = state.pieces;
  state.worker.request(std::move(in));
  state.status = "computing";
}

bool apply_worker_result(AppState& state, double aspect) {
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
      if (shown.requested) state.surface = *shown.requested;
      if (!shown.mesh_path.empty()) state.mesh_path = shown.mesh_path;
      state.method = state.result->method;
    }
    return true;
  }
  FlattenOutput& out = *o->output;
  try {
    const bool new_source = out.source != state.uploaded_source;
    if (new_source) {
      state.catmull_gpu.emplace(out.source->catmull);
      state.uploaded_source = out.source;
      state.hover = HoverState{};
      state.frame_on_next_result = true;
    }
    if (out.flat.mesh.num_faces() == 0) {
      state.flat_gpu.reset();
      state.seams_gpu.reset();
      state.last_upload = "no pieces";
    } else if (!state.flat_gpu || !state.result || new_source) {
      upload_full(state, out.flat);
    } else {
      const BufferUpdate plan =
          plan_buffer_update(state.result->flat.mesh, state.result->flat.piece, out.flat.mesh, out.flat.piece);
      if (plan.kind == BufferUpdate::Kind::full) {
        upload_full(state, out.flat);
      } else if (plan.kind == BufferUpdate::Kind::uv_span) {
        state.flat_gpu->update_uv(plan.first_uv, out.flat.mesh.UV.middleRows(plan.first_uv, plan.count));
        state.last_upload = "UV rows " + std::to_string(plan.first_uv) + ".." +
                            std::to_string(plan.first_uv + plan.count - 1) + " of " +
                            std::to_string(out.flat.mesh.UV.rows());
      } else {
        state.last_upload = "unchanged";
      }
    }
  } catch (const std::exception& e) {
    state.error = e.what();
    state.status = "failed";
    return true;
  }
  char line[160];
  std::snprintf(line, sizeof line, "%s: %d pieces, %d triangles in %.1f ms", out.flat.method.c_str(),
                out.flat.num_pieces, out.flat.mesh.num_faces(), out.ms);
  state.status = line;
  if (!out.warning.empty()) state.error = out.warning;
  state.heat_dirty = true;
  if (state.selected_piece >= static_cast<int>(out.stats.size())) state.selected_piece = -1;
  state.result = std::move(out);
  if (state.frame_on_next_result) {
    reset_cameras(state, aspect);
    if (state.fixed_square > 0) {
      state.scene.texture.square = state.fixed_square;
    } else if (const render::MeshBuffers* m = shown_flat(state)) {
      state.scene.texture.square = nice_square(m->bounds());
    }
    state.frame_on_next_result = false;
  }
  return true;
}

void prepare_scene(AppState& state) {
  render::Scene& s = state.scene;
  s.catmull = state.catmull_gpu ? &*state.catmull_gpu : nullptr;
  s.flat = shown_flat(state);
  s.seams = (state.show_seams && state.seams_gpu) ? &*state.seams_gpu : nullptr;
  s.catmull_square = s.texture.square;
  s.texture.image = state.image ? &*state.image : nullptr;
  if (state.result) {
    s.catmull_label = state.result->source->catmull_label;
    s.flat_label = state.flat_gpu ? state.result->flat.method : "no piece yet";
  }
  // The highlighted curve: the one under the cursor, else the selected piece's initial curve.
  std::optional<InitialCurve> want = state.hover.curve;
  if (!want && state.result && state.selected_piece >= 0 &&
      state.selected_piece < static_cast<int>(state.result->pieces.size()))
    want = state.result->pieces[static_cast<size_t>(state.selected_piece)].curve;
  const bool same = want && state.hover.shown && want->family == state.hover.shown->family &&
                    want->index == state.hover.shown->index && want->from == state.hover.shown->from &&
                    want->to == state.hover.shown->to;
  if (!want) {
    state.highlight_gpu.reset();
    state.hover.shown.reset();
  } else if (!same && state.result && state.result->source->grid) {
    state.highlight_gpu.emplace(curve_segments(*state.result->source->grid, *want));
    state.hover.shown = want;
  }
  s.highlight = state.highlight_gpu ? &*state.highlight_gpu : nullptr;

  if (!state.flat_gpu || !state.result || !state.heat_dirty) return;
  state.heat_dirty = false;
  const LoadedSource& src = *state.result->source;
  const HeatValues h =
      compute_heat_field(state.heat_field, state.result->flat, src.grid ? &*src.grid : nullptr, src.surface.get());
  if (h.per_vertex) {
    state.flat_gpu->update_vertex_scalar(0, h.values);
    s.heat.location = render::ScalarLocation::vertex;
  } else {
    state.flat_gpu->update_face_scalar(0, h.values);
    s.heat.location = render::ScalarLocation::face;
  }
  s.heat.colormap = h.diverging ? render::ColormapKind::diverging : render::ColormapKind::viridis;
  s.heat.center_zero = h.diverging;
  s.heat.title = h.title;
  if (h.fixed_range) {  // categorical fields keep their range; others follow the panel's choice
    s.heat.auto_range = false;
    s.heat.min = h.fixed_range->first;
    s.heat.max = h.fixed_range->second;
  }
}

void open_mesh_file(AppState& state, const std::string& path) {
  state.use_mesh = true;
  state.mesh_path = path;
  state.pieces.specs.clear();
  state.selected_piece = -1;
  if (!find_method(state.method).meshes) state.method = "catmull";
  request_flatten(state);
}

bool pick_curve(AppState& state, const InitialCurve& curve) {
  if (!find_method(state.method).pieces) {
    state.error = state.method + ": picking a curve needs a piecewise method (revolution, geodesic, relax)";
    return false;
  }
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
