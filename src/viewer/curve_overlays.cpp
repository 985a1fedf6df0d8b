#include "curve_overlays.h"

#include <exception>

#include "app_state.h"
#include "curve_actions.h"

namespace unfurl::viewer {

void prepare_curve_overlays(AppState& state) {
  CurveToolLines& o = state.curve_lines;
  CurveTool& tool = state.curve_tool;
  // First, so a job's outcome is taken (and dropped) even when its curves are gone.
  update_curve_smoothing(state);
  const TriMesh* mesh = state.uploaded_source ? state.uploaded_source->curve_mesh() : nullptr;
  if (!mesh || !state.source_graph || tool.curves.empty()) {
    if (o.serial != -1 || o.preview_serial != -1) o = CurveToolLines{};
    return;
  }
  if (o.preview_serial != tool.preview_serial || o.mesh != mesh) {
    o.preview.reset();
    o.preview_serial = tool.preview_serial;
    const std::vector<render::Segment3> p = surface_curve_segments(*mesh, tool.preview);
    if (!p.empty()) o.preview.emplace(p);
  }
  if (o.serial != tool.serial || o.mesh != mesh) {
    o.jagged.reset(), o.smoothed.reset(), o.marks.reset();
    o.serial = tool.serial;
    o.mesh = mesh;
    try {
      std::vector<render::Segment3> jagged, smoothed;
      for (const ToolCurve& c : tool.curves) {
        const std::vector<render::Segment3> j = surface_curve_segments(*mesh, c.jagged);
        jagged.insert(jagged.end(), j.begin(), j.end());
        if (c.smoothed) {
          const std::vector<render::Segment3> s = surface_curve_segments(*mesh, c.smoothed->curve);
          smoothed.insert(smoothed.end(), s.begin(), s.end());
        }
      }
      o.jagged_segments = static_cast<int>(jagged.size());
      o.smoothed_segments = static_cast<int>(smoothed.size());
      if (!jagged.empty()) o.jagged.emplace(jagged);
      if (!smoothed.empty()) o.smoothed.emplace(smoothed);
      const std::vector<render::Segment3> marks = pick_markers(*mesh, tool, 1.5 * state.source_graph->mean_edge);
      if (!marks.empty()) o.marks.emplace(marks);
    } catch (const std::exception& e) {
      tool.error = e.what();
    }
  }
  render::Scene& s = state.scene;
  if (o.jagged) s.overlays.push_back({&*o.jagged, kJaggedCurveColor, 2.0f});
  if (o.marks) s.overlays.push_back({&*o.marks, kJaggedCurveColor, 3.0f});
  if (o.smoothed) s.overlays.push_back({&*o.smoothed, kSmoothCurveColor, 3.0f});
  if (o.preview && tool.active) s.overlays.push_back({&*o.preview, kPreviewCurveColor, 1.5f});
}

}  // namespace unfurl::viewer
