#pragma once
/// The curve tool's lines over the surface (drawn through render::Scene::overlays): every curve as
/// drawn (jagged, the clicked points joined by shortest edge paths) with a cross at each clicked
/// point, and beside it its smoothing, rebuilt when the tool changes.
#include <Eigen/Core>
#include <optional>

#include "render/line_buffers.h"

namespace unfurl::viewer {

struct AppState;

/// Colours of the curve tool's lines: jagged (and the crosses) F2BF00 (amber, apart from the red seams),
/// smoothed 00A64D.
inline const Eigen::Vector3f kJaggedCurveColor{0.95f, 0.75f, 0.0f};
inline const Eigen::Vector3f kSmoothCurveColor{0.0f, 0.65f, 0.3f};
/// The hover preview of the next leg: a paler amber, thinner.
inline const Eigen::Vector3f kPreviewCurveColor{1.0f, 0.88f, 0.45f};

/// The GPU copies of the curve tool's lines and what they were made from.
struct CurveToolLines {
  std::optional<render::LineBuffers> jagged, smoothed, marks;
  long long serial = -1;   ///< CurveTool::serial they show
  const void* mesh = nullptr;  ///< the mesh they were made on
  int jagged_segments = 0, smoothed_segments = 0;
  std::optional<render::LineBuffers> preview;
  long long preview_serial = -1;  ///< CurveTool::preview_serial it shows
};

/// Takes the curve tool's finished smoothings and sends its stale curves to the worker
/// (update_curve_smoothing: off the frame, timed in curve_tool.smooth_ms), rebuilds its lines when the tool changed and appends them to state.scene.overlays, with the hover
/// preview of the next leg. Nothing on a built-in surface. Needs a current context.
void prepare_curve_overlays(AppState& state);

}  // namespace unfurl::viewer
