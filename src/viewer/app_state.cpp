#include "app_state.h"

#include <algorithm>

#include "render/hud.h"

namespace unfurl::viewer {

namespace {

// About 12 squares across the larger side of the UV layout, rounded to a nice length.
double nice_square(const Eigen::AlignedBox2d& uv) {
  const double extent = uv.sizes().maxCoeff();
  const double s = render::nice_length(extent / 12.0);
  return s > 0.0 ? s : 1.0;
}

}  // namespace

void reset_cameras(AppState& state, double aspect) {
  if (!state.flat_gpu) return;
  const double half_aspect = state.scene.mode == render::ViewMode::split ? 0.5 * aspect : aspect;
  state.scene.camera = render::OrbitCamera::framing(state.flat_gpu->bounds(), std::max(half_aspect, 0.1), -0.9, 0.45);
  state.scene.pattern_camera = render::PatternCamera::framing(state.flat_gpu->uv_bounds(), aspect, 0.06);
}

void upload_meshes(AppState& state, double aspect) {
  state.catmull_gpu.reset();
  state.flat_gpu.reset();
  state.seams_gpu.reset();
  state.uploaded_heat_field.reset();
  render::MeshFields fields;
  fields.vertex_scalar = state.meshes.flat.V.col(2);
  state.catmull_gpu.emplace(state.meshes.catmull);
  state.flat_gpu.emplace(state.meshes.flat, fields);
  state.seams_gpu.emplace(state.meshes.seams);
  state.scene.texture.square = nice_square(state.flat_gpu->uv_bounds());
  state.scene.catmull_square = nice_square(state.catmull_gpu->uv_bounds());
  state.scene.catmull_label = state.meshes.catmull_label;
  state.scene.flat_label = state.meshes.flat_label;
  reset_cameras(state, aspect);
}

void prepare_scene(AppState& state) {
  render::Scene& s = state.scene;
  s.catmull = state.catmull_gpu ? &*state.catmull_gpu : nullptr;
  s.flat = state.flat_gpu ? &*state.flat_gpu : nullptr;
  s.seams = (state.show_seams && state.seams_gpu) ? &*state.seams_gpu : nullptr;
  if (!state.flat_gpu) return;
  switch (state.heat_field) {
    case HeatField::flat_area:
    case HeatField::catmull_area:
      s.heat.location = render::ScalarLocation::face;
      break;
    case HeatField::height:
      s.heat.location = render::ScalarLocation::vertex;
      s.heat.title = "z mm";
      break;
  }
  if (state.uploaded_heat_field == state.heat_field) return;
  // Defaults per field on a change; the panel can override them afterwards.
  const bool area = state.heat_field != HeatField::height;
  s.heat.colormap = area ? render::ColormapKind::diverging : render::ColormapKind::viridis;
  s.heat.center_zero = area;
  if (state.heat_field == HeatField::flat_area) {
    state.flat_gpu->update_face_scalar(0, log_area_ratio(state.meshes.flat));
    s.heat.title = "log2 area, flat";
  } else if (state.heat_field == HeatField::catmull_area) {
    state.flat_gpu->update_face_scalar(0, log_area_ratio(state.meshes.catmull));
    s.heat.title = "log2 area, Catmull";
  }
  state.uploaded_heat_field = state.heat_field;
}

}  // namespace unfurl::viewer
