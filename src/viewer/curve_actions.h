#pragma once
/// What the curve tool's clicks, keys and buttons do to the viewer (curve_tool.h holds the curves
/// themselves): a click adds the surface point under the cursor (ray_pick), Cut sends the tool's
/// curves with every computation (the mesh cut along them and the pieces flattened by the chosen
/// method, flatten_cut in the flatten worker), Save and Load go through the curves file. Errors go to
/// state.curve_tool.error, shown in the curve panel. No ImGui.
#include <optional>
#include <string>
#include <utility>

#include "app_state.h"

namespace unfurl::viewer {

/// The point where the camera ray through window position (x, y) first meets the shown mesh file
/// (ray_pick on state.source_triangles; the split view's halves as scene_ray), or nullopt (a built-in
/// surface, outside the scene, the pattern view, a miss).
std::optional<SurfacePoint> surface_point_under(const AppState& state, double x, double y, const WindowRect& scene);

/// A click of the curve tool at window position (x, y) of state.layout.scene: adds the surface point
/// under it to the current curve. False (curve_tool.error set) on a miss or a point that cannot be
/// joined.
bool click_curve_point(AppState& state, double x, double y);

/// The curve tool's hover preview (preview_curve_point) for the cursor at window position (x, y)
/// (nullopt: off the scene, under a window, or dragging): recomputed when the cursor moved (`moved`)
/// or the curves changed since the last preview. False when the tool is off or the preview unchanged.
bool update_curve_preview(AppState& state, std::optional<std::pair<double, double>> cursor, bool moved);

/// The curve tool's smoothing off the frame, once per frame: takes the outcome of a finished job
/// (apply_curve_smoothing: results for curves asked for again since are dropped) and sends the
/// stale curves to state.curve_smoother (stale_curves_job), so a jagged curve shows at once and its
/// smoothing when it is ready. True when a result was applied.
bool update_curve_smoothing(AppState& state);

/// True while the curve smoothing has a job running or queued or a curve waits for one.
bool curve_smoothing_busy(const AppState& state);

/// Cut: the tool's curves (smoothed where their smoothing is on) become state.cuts, picked pieces are
/// dropped (their vertices are the uncut mesh's) and the result is recomputed. False (error set) when
/// no mesh is shown or no curve has two points.
bool cut_along_tool_curves(AppState& state);

/// Drops the cut and recomputes the mesh whole.
void uncut(AppState& state);

/// Writes the tool's curves (as they are cut) to curve_tool.path; false with the error otherwise.
bool save_curves(AppState& state);

/// Adds the curves of curve_tool.path to the tool (cut as they are); false with the error otherwise
/// (unreadable, malformed, drawn on another mesh).
bool load_curves(AppState& state);

/// Keeps the tool in step with a new source: its curves are dropped when `out` shows another mesh
/// file, and a result cut along curves the tool does not have yet (--cuts at start) gives them to it.
void sync_curve_tool(AppState& state, const FlattenOutput& out);

/// One line about the cut of `out` ("" when it was not cut): "cut along 2 curves into 3 pieces:
/// 48 seam edges, all open, 123.4 mm" (or "..., 46 of them open" when the method joined some).
std::string describe_cut(const FlattenOutput& out);

}  // namespace unfurl::viewer
