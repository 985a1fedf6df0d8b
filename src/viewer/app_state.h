#pragma once
/// All of the viewer's state in one value (DESIGN.md, convention 5): what the user asked for (source,
/// method, pieces), the worker computing it, the last result and its GPU copies, the scene being
/// shown, picking, mouse interaction, timing, and the last error. Panels and input handlers are free
/// functions that take an AppState&.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "buffer_update.h"
#include "core/surface/formula/formula_surface.h"
#include "core/curves/triangle_grid.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/io/gltf_flattening.h"
#include "curve_overlays.h"
#include "curve_tool.h"
#include "draft_curve.h"
#include "flatten_worker.h"
#include "heat_fields.h"
#include "layout.h"
#include "pattern_settings.h"
#include "render/line_buffers.h"
#include "render/mesh_buffers.h"
#include "render/scene.h"
#include "render/texture.h"

namespace unfurl::viewer {

struct MouseState {
  bool rotating = false;  ///< left button held over the scene
  bool panning = false;   ///< right or middle button held over the scene
  double last_x = 0.0;
  double last_y = 0.0;
  bool left_was_down = false;
  bool right_was_down = false;  ///< right or middle button, last frame
  double pending_scroll = 0.0;  ///< wheel steps since the last frame (from the scroll callback)
  /// The cursor as the event queue last reported it (the cursor callback), in order with the button
  /// events; glfwGetCursorPos asks the window system for where the cursor is now instead.
  bool has_cursor_event = false;
  double cursor_event_x = 0.0, cursor_event_y = 0.0;
  /// Where the left / right (or middle) button went down, from the button callback: a slow frame
  /// sees the press late, and the drag still starts here (nullopt-like: has_* false until a press).
  bool has_left_event = false, has_right_event = false;
  double left_event_x = 0.0, left_event_y = 0.0, right_event_x = 0.0, right_event_y = 0.0;
  /// Where the left / right button came up, from the callback: a drag ends there, not where the
  /// cursor is at the next frame.
  bool has_left_release = false, has_right_release = false;
  /// Left clicks (press and release less than 4 px apart) since the last frame, at their release
  /// positions, from the button callback: a slow frame handles every one, none is lost.
  std::vector<std::pair<double, double>> clicks;
  bool callback_left_down = false;  ///< the callback saw the left press of the click in progress
  double callback_press_x = 0.0, callback_press_y = 0.0;
  double left_release_x = 0.0, left_release_y = 0.0, right_release_x = 0.0, right_release_y = 0.0;
  double preview_x = -1.0, preview_y = -1.0;  ///< where the curve tool's preview last looked
};

struct FrameStats {
  double last_ms = 0.0;      ///< duration of the last frame
  double smoothed_ms = 0.0;  ///< exponential average
  long long frames = 0;      ///< frames drawn so far
};

/// The isoparametric (or, on a mesh file, the vertex) under the cursor and the GPU line that shows it.
struct HoverState {
  std::optional<InitialCurve> curve;  ///< under the cursor (3D views of a built-in surface)
  std::optional<int> vertex;          ///< under the cursor (3D views of a mesh file, piece methods)
  std::optional<InitialCurve> shown;  ///< what highlight_gpu holds
  double x = -1.0, y = -1.0;          ///< cursor (window units) the hover was computed at
};

/// One chart of the shown flattening on the GPU: re-flattening a piece uploads only its buffers; the
/// chart's mesh itself lives once, in AppState::result.
struct FlatChartGpu {
  FlatChartGpu(const Chart& chart, const render::MeshFields& fields)
      : held{chart.id, chart.faces_id, chart.placement}, buffers(chart.mesh, fields) {}
  HeldChart held;  ///< the identities of what the buffers hold, and where it was last shown
  int chart = 0;   ///< index of the chart in result->flat.charts
  render::MeshBuffers buffers;
};

/// What an overlay's GPU lines were made from: they are rebuilt only when this changes.
struct OverlayKey {
  long long result = -1;  ///< AppState::result_serial they belong to
  std::uint64_t chart = 0;  ///< the chart id they were made for (0: none)
  std::string field;        ///< isolines: the field
  int levels = 0;           ///< isolines: how many
  std::vector<int> vertices;  ///< the draft: its vertices and the hovered one
  bool operator==(const OverlayKey&) const = default;
};

/// The lines drawn over the surface besides seams and highlight (render::LineOverlay): the mesh curve
/// being drawn, the selected mesh piece's initial curve and its parallels, the isolines of a field.
struct OverlayLines {
  std::optional<render::LineBuffers> draft, piece_curve, parallels, isolines;
  OverlayKey draft_key, piece_key, isolines_key;
  int isoline_segments = 0;  ///< segments of the isolines shown (scripted runs print it)
  int parallel_segments = 0;
  int parallel_levels = 0;
};

struct AppState {
  // What is asked for.
  bool use_mesh = false;  ///< mesh file instead of a built-in surface
  bool use_formula = false;  ///< the formula box's surface instead of a built-in (surface.formula)
  SurfaceSpec surface;    ///< built-in or formula surface, parameters and grid (0 = default grid)
  std::string formula_text;                 ///< what the formula box holds (may not compile)
  std::string formula_error;                ///< why formula_text does not make a surface, or ""
  std::vector<FormulaParam> formula_params;  ///< the parameters of the last good formula
  std::string mesh_path;                     ///< a mesh file or a CAD file (STEP, IGES)
  std::pair<int, int> cad_grid{65, 65};      ///< CAD files: every face's grid (--grid)
  cli::FaceGroups join_faces;                ///< CAD files: faces joined into one piece each (--join-faces)
  LengthUnit mesh_units = LengthUnit::mm;  ///< the unit of the mesh file's coordinates (--units)
  std::string method = "geodesic";
  FlattenOptions options;  ///< the method options (registry); the pieces come from `pieces`
  PieceList pieces;

  // Computing it.
  FlattenWorker worker;
  std::optional<FlattenOutput> result;  ///< last finished computation
  std::string status;                   ///< one line about the last job ("12 pieces in 35 ms", "cancelled")
  std::string pending_drop;             ///< a path dropped on the window, loaded next frame

  // Its GPU copies.
  std::optional<render::MeshBuffers> catmull_gpu;
  std::vector<std::unique_ptr<FlatChartGpu>> flat_gpu;  ///< one per chart with faces, in chart order
  MatrixX3d source_normals;  ///< smooth normals of the whole source surface, shared by every piece
  std::optional<render::LineBuffers> seams_gpu;
  std::optional<render::LineBuffers> highlight_gpu;
  std::shared_ptr<const LoadedSource> uploaded_source;  ///< what catmull_gpu shows
  float sidebar_overflow = 0;    ///< pixels the sidebar's widest item reached past its edge in the last frame
  std::string last_upload;       ///< how the last result reached the GPU (describe_uploads)
  std::string last_heat_upload;  ///< which pieces the last heat field refresh rewrote ("2 of 5 pieces")
  bool frame_on_next_result = true;
  long long result_serial = 0;  ///< results applied so far (keys the overlays)

  // The graph clicked vertices are joined on (of uploaded_source->curve_mesh(): a mesh file's mesh or
  // a surface's grid mesh; shared with the
  // curve smoothing's jobs, and keeping that source, whose mesh it points into, alive for them), the
  // curve being drawn, and the overlays.
  std::shared_ptr<const MeshGraph> source_graph;
  DraftCurve draft;
  OverlayLines overlays;
  std::string isoline_field;  ///< a vertex field of scalar_fields() or "distance" ("": no isolines)
  int isoline_levels = 10;

  // The curve tool (curve_tool.h): its curves, the triangles its clicks are cast against (of
  // uploaded_source->curve_mesh()), their GPU lines, and the curves the mesh is cut along (the Cut
  // button, --cuts), sent with every computation on that source until uncut.
  CurveTool curve_tool;
  CurveSmoothingWorker curve_smoother;  ///< smooths the tool's curves off the frame (curve_smoothing_worker.h)
  std::optional<TriangleGrid> source_triangles;
  CurveToolLines curve_lines;
  std::optional<SurfaceCurveSet> cuts;
  std::string cuts_name;  ///< where `cuts` came from (a file, or "curve tool"), for messages

  // The scene.
  render::Scene scene;
  std::string heat_field = "area";  ///< a name of scalar_fields()
  bool heat_dirty = true;           ///< the pieces' scalar field must be recomputed
  bool show_seams = true;
  double fixed_square = 0;  ///< texture square in mm kept on new results (0: chosen from the surface's size)
  std::optional<render::ImageTexture> image;
  std::string image_path;
  int selected_piece = -1;
  HoverState hover;
  /// The panel's export and screenshot paths: a name suggested for each result (suggest_output_path:
  /// source and method, never an existing file) until the user types another.
  std::string export_path, export_suggestion;
  GltfLayout gltf_layout = GltfLayout::surface;  ///< what a glTF export holds (--gltf-layout, the panel)
  std::string screenshot_path, screenshot_suggestion;
  std::string confirm_overwrite;  ///< a path that exists, waiting for "overwrite" or "keep" in the panel

  // The pattern (pattern_view.h): the Pattern panel's settings, and the pattern made from them, which
  // the pattern view shows (in its layout, with its marks) and the panel exports.
  PatternSettings pattern_settings;
  PatternView pattern;
  bool pattern_wanted = false;  ///< make the pattern outside the pattern view too (panel open, scripted export)
  bool screenshot_requested = false;

  // Interaction and bookkeeping.
  ViewerLayout layout;  ///< sidebar and scene rectangles of this frame (main sets it before input)
  MouseState mouse;
  FrameStats stats;
  std::string gl_renderer;
  int msaa_samples = 0;  ///< samples per pixel the renderer uses (<= 1: none)
  std::string error;     ///< last error, shown in the sidebar status line
};

/// Sends what `state` asks for to the worker (cancelling a running computation).
void request_flatten(AppState& state);

/// Takes a finished computation from the worker, if any, and uploads it: the Catmull mesh when the
/// source changed, the flattening chart by chart through plan_chart_uploads (a chart already held
/// keeps its buffers and is shown at its new placement; one with the same triangles gets its UVs
/// rewritten; only new triangles are uploaded). Errors go to state.error. Needs a current context. Returns true
/// when an outcome arrived.
bool apply_worker_result(AppState& state, int width, int height);

/// Makes the scene's pointers point at the uploaded buffers, uploads the heat field when it changed
/// (only to the pieces whose values changed) and the highlighted curve when it moved. Call once per
/// frame before render_scene.
void prepare_scene(AppState& state);

/// Frames the 3D and pattern cameras on the meshes again, for a scene of `width` x `height` pixels
/// (the pattern clear of its legend and scale bar: render::frame_pattern).
void reset_cameras(AppState& state, int width, int height);

/// A file dropped on the window (or opened): shows that mesh, forgets the picked pieces, keeps the
/// method if it works on meshes (else catmull, which uses the file's own UVs), and recomputes.
void open_mesh_file(AppState& state, const std::string& path);

/// Picks `curve` as a new piece with the automatic thresholds and recomputes; false (with
/// state.error set) when it is already picked or the method does not grow pieces.
bool pick_curve(AppState& state, const InitialCurve& curve);
/// The same for a curve on a mesh file (the vertex path or points of mesh_curve.h).
bool pick_mesh_curve(AppState& state, const MeshCurve& curve);

/// A click on vertex v of the shown mesh: adds it to state.draft, and when that completes the curve
/// (click_vertex) picks it (pick_mesh_curve) and clears the draft. False (state.error set) when the
/// method grows no pieces or the completed curve was refused; the draft is kept then.
bool click_mesh_vertex(AppState& state, int v);
/// Picks the draft as it is (two or more vertices) and clears it; false (state.error set) otherwise.
bool finish_draft(AppState& state);

}  // namespace unfurl::viewer
