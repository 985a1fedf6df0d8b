#pragma once
/// The viewer's curve tool on a mesh file (issue 14, part 5): seam curves drawn by clicking surface
/// points, each curve the clicked points joined by shortest edge paths (draw_surface_curve, Lawonn
/// 2014, section 3.2.3: the jagged initial curve) and shown beside its smoothing (smooth_surface_curve,
/// section 3.2.4) at the tool's max deviation and closeness (the balance beta); the curves are saved
/// to and loaded from the curves file (io/surface_curves_json.h) and cut along (flatten_cut.h). Plain
/// values and functions: no GL, no ImGui, no AppState.
#include <optional>
#include <string>
#include <vector>

#include "core/curves/smooth_surface_curve.h"
#include "core/curves/surface_curve.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "curve_smoothing_worker.h"
#include "render/line_buffers.h"

namespace unfurl::viewer {

/// One curve of the tool.
struct ToolCurve {
  std::string name;
  bool closed = false;
  /// The clicked points, in order (empty for a curve loaded from a file: then `jagged` is the file's).
  std::vector<SurfacePoint> picks;
  /// The curve through the picks (draw_surface_curve), or as loaded; no points while fewer than 2 picks.
  SurfaceCurve jagged;
  /// Cut along the smoothing (true for drawn curves) or along `jagged` as it is (loaded curves, which
  /// `unfurl flatten --cuts` also cuts as they are).
  bool smooth = true;
  /// The smoothing of `jagged` at the tool's options (when `smooth` and `jagged` has points).
  std::optional<SmoothCurveResult> smoothed;
  bool stale = true;  ///< `smoothed` is out of date and not yet asked for
  /// The ticket of the smoothing job computing it (curve_smoothing_worker.h; 0: none): its result
  /// replaces `smoothed` when it arrives, unless the curve was asked for again since.
  long long pending = 0;
};

/// The tool: its curves, the one clicks extend, and the smoothing options.
struct CurveTool {
  bool active = false;  ///< clicks on the mesh add points to the current curve (instead of picking pieces)
  std::string mesh_path;  ///< the mesh file the curves are drawn on (another one clears them)
  std::vector<ToolCurve> curves;
  int current = -1;  ///< the curve clicks extend; -1: the next click starts a new one
  /// The smoothing's options: max_deviation (mm, the panel's slider) and balance (the closeness
  /// parameter beta of smooth_surface_curve.h, 0 smoothest, towards 1 closest to the drawn curve).
  SmoothCurveOptions smoothing;
  double smooth_ms = 0;      ///< wall time of the last smoothing (in the frame or a job) that smoothed something
  int smoothed_count = 0;    ///< curves that smoothing smoothed
  int dropped_results = 0;   ///< job results dropped because their curve was asked for again (or removed) since
  long long serial = 0;      ///< bumped by every change of what is shown (keys the overlay)
  std::string path = "curves.json";  ///< the panel's file box
  std::string message;       ///< what the last save, load or cut did
  std::string error;         ///< why the last action failed ("" when it did not)
  unsigned keys_held = 0;    ///< the tool's keys down in the last frame (a held key acts once)
  /// The hover preview: the shortest path a click at the surface point under the cursor would add to
  /// the current curve (from its last pick), empty when there is none (no current curve, off the mesh).
  SurfaceCurve preview;
  std::optional<SurfacePoint> preview_to;  ///< the point `preview` leads to
  long long preview_serial = 0;            ///< bumped when `preview` changes (keys its overlay)
  long long preview_of = -1;               ///< the `serial` of the curves the preview was made for
};

/// The points of curve c as they are cut: its smoothing when c.smooth (and it is up to date, not
/// waiting for a job), else c.jagged; empty when it has fewer than 2 points.
const SurfaceCurve& cut_curve(const ToolCurve& c);

/// Adds point p (on g.mesh) to the current curve, starting a new one ("curve K") when there is none,
/// and redraws its jagged curve. False, with tool.error set and the curve as it was, when p is not on
/// the mesh or cannot be joined to the previous point (another component).
bool add_curve_point(CurveTool& tool, const MeshGraph& g, const SurfacePoint& p);

/// The hover preview towards p (nullopt: the cursor is off the mesh): tool.preview becomes the path
/// draw_surface_curve joins from the current curve's last pick to p, exactly the leg a click at p adds;
/// empty when no curve is being drawn, p is nullopt or cannot be joined. Recomputed only when p moved
/// to another point; the curves themselves are untouched. True when the preview changed.
bool preview_curve_point(CurveTool& tool, const MeshGraph& g, const std::optional<SurfacePoint>& p);

/// Removes the last point of the current curve (of the last curve when none is current; a curve left
/// without points is removed). False when there is nothing to undo.
bool undo_curve_point(CurveTool& tool, const MeshGraph& g);

/// Closes the current curve (the last point joined back to the first) and ends it. False, with
/// tool.error set and the curve left open, when it has fewer than 3 distinct vertices.
bool close_curve(CurveTool& tool, const MeshGraph& g);

/// Ends the current curve as it is (open): the next click starts a new one. A curve with a single
/// point is dropped.
void finish_curve(CurveTool& tool);

/// Removes curve k (false when out of range).
bool remove_curve(CurveTool& tool, int k);

/// The steps of r whose total turning rose above the step before's (turning_history) by more than
/// kTurningRiseAllowed of the input's: the rounding the smoothing allows (smooth_surface_curve.h),
/// so 0 unless `free` or the result also reports the rise as a problem.
int turning_rises(const SmoothCurveResult& r);

/// Marks every curve for smoothing again (after the options changed).
void restale_curves(CurveTool& tool);

/// Smooths every stale curve, and every one waiting for a job (whose result is then dropped), with
/// tool.smoothing (smooth_surface_curve) here and now, timing it in tool.smooth_ms: what a cut or a
/// save needs before it goes on. A curve the smoothing refuses gets tool.error and no smoothing.
/// Returns the curves smoothed.
int smooth_curves(CurveTool& tool, const MeshGraph& g);

/// The job smoothing the stale curves off the frame (on g, shared with the job): each stale curve
/// with smoothing on and 2 points or more goes in with a new ticket of `worker`, kept in its
/// `pending`, and is no longer stale; a stale curve with nothing to smooth is settled here (no
/// smoothing). No items when no curve is stale.
CurveSmoothingInput stale_curves_job(CurveTool& tool, std::shared_ptr<const MeshGraph> g, CurveSmoothingWorker& worker);

/// Applies a finished job's outcome: each result goes to the curve still waiting for its ticket (its
/// `smoothed`, or tool.error for a refusal), timed in tool.smooth_ms; results whose curve changed,
/// was asked for again or removed since are dropped (counted in tool.dropped_results). Returns the
/// curves updated.
int apply_curve_smoothing(CurveTool& tool, const CurveSmoothingOutcome& outcome);

/// The curves to cut along or save: cut_curve of every curve with points, on a mesh of `vertex_count`
/// vertices. Throws InvalidInput "curve tool: no curve ..." when there is none.
SurfaceCurveSet tool_curve_set(const CurveTool& tool, int vertex_count);

/// Writes tool_curve_set to `path` (write_surface_curves). Throws IoError / InvalidInput.
void save_tool_curves(const CurveTool& tool, int vertex_count, const std::string& path);

/// Adds the curves of `set` to the tool as loaded curves (smooth off, cut as they are), after checking
/// them against `mesh` (vertex count, check_surface_curves); `where` names the file in messages.
/// Throws InvalidInput "<where>: drawn on a mesh of N vertices, the shown mesh has M" or as
/// check_surface_curves does; the tool is unchanged then.
void add_loaded_curves(CurveTool& tool, const TriMesh& mesh, const SurfaceCurveSet& set, const std::string& where);

/// Reads `path` (read_surface_curves) and adds its curves (add_loaded_curves).
void load_tool_curves(CurveTool& tool, const TriMesh& mesh, const std::string& path);

/// The segments of a surface curve on `mesh` (its closing segment included when closed), zero-length
/// ones left out, for a LineBuffers.
std::vector<render::Segment3> surface_curve_segments(const TriMesh& mesh, const SurfaceCurve& curve);

/// A small three-armed cross (arms of `size` mm along x, y and z) at each pick of every curve.
std::vector<render::Segment3> pick_markers(const TriMesh& mesh, const CurveTool& tool, double size);

}  // namespace unfurl::viewer
