#pragma once
/// The viewer's command line, parsed into a plain value (no GL, no ImGui), so that scripted runs
/// (tests, screenshots) can set up what a user would click.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/parse/face_groups.h"
#include "core/curves/surface_curve.h"
#include "core/flatten/grid/grid_piece.h"
#include "core/flatten/mesh/mesh_curve.h"
#include "core/flatten/registry.h"
#include "core/io/gltf_flattening.h"
#include "core/io/length_unit.h"
#include "heat_fields.h"
#include "pattern_settings.h"
#include "render/scene.h"

namespace unfurl::viewer {

struct ViewerOptions {
  std::string mesh_path;                            ///< positional: a mesh file (or a CAD file: STEP, IGES) instead of a built-in surface
  cli::FaceGroups join_faces;                       ///< --join-faces G: a CAD file's faces joined into one piece each
  std::optional<LengthUnit> units;                  ///< --units mm|cm|m|in: the mesh file's unit (absent: mm)
  std::string surface = "cone";                     ///< --surface NAME (a built-in), or the formula's label
  std::string formula;  ///< --surface 'x=..;y=..;z=..' or FILE.surface: the statements (surface_formula.h)
  std::string domain;   ///< --domain U0:U1,V0:V1 (formulas only)
  std::string type_formula;  ///< --type-formula TEXT|FILE.surface: once the first result is shown, the
                             ///< text is typed into the formula box key by key (scripted), then the outcome printed
  std::map<std::string, double> params;             ///< --param k=v (repeatable)
  int nu = 0, nv = 0;                               ///< --grid NUxNV (0: the surface's default)
  std::string method;                               ///< --method M ("" : geodesic for surfaces, catmull for meshes)
  std::vector<InitialCurve> picks;                  ///< --pick u=I | v=J (repeatable): picked initial curves, in order
  std::vector<MeshCurve> mesh_picks;                ///< --pick v:I,J,... | p:X,Y,Z/... (also --curve): on a mesh file
  bool auto_cover = true;                           ///< --no-auto: only the picked curves
  std::optional<double> threshold;                  ///< --threshold T: left and right thresholds of every piece
  render::ViewMode view = render::ViewMode::split;  ///< --view
  std::optional<std::string> heat;                  ///< --heat FIELD (implies --view heat unless --view is given)
  /// --click X,Y (repeatable): scripted clicks at window positions (X, Y), in order; on a mesh file
  /// each adds the vertex under it to the curve being drawn, which grows a piece after the last one.
  std::vector<std::array<double, 2>> clicks;
  /// --cuts CURVES.json (mesh files, as `unfurl flatten --cuts`): the curves, read while parsing, cut
  /// along at start (the pieces flattened with the method) and shown in the curve tool.
  std::string cuts_path;
  std::optional<SurfaceCurveSet> cuts;
  /// The curve tool, scripted: --curve-tool turns it on (the --click points then draw a seam curve,
  /// joined by shortest paths, instead of growing a piece); --close-curve closes that curve after the
  /// last click and --cut-curves then cuts along the tool's curves (as the panel's buttons do);
  /// --max-deviation D, --balance B, --monotone and --free set its smoothing (as `unfurl curve smooth` takes
  /// them);
  /// --save-curves FILE writes its curves at the end (as the panel's save).
  bool curve_tool = false;
  bool close_curve = false;
  bool cut_curves = false;
  std::optional<double> max_deviation, balance;
  bool monotone = false;  ///< --monotone: SmoothCurveOptions::monotone (every step one sweep)
  bool free = false;      ///< --free: SmoothCurveOptions::free (the free iteration; the turning can rise)
  std::string save_curves;
  std::string isolines;                             ///< --isolines FIELD: a vertex field or "distance" ("": none)
  int isoline_levels = 10;                          ///< --isoline-levels N
  std::optional<double> reflatten_threshold;  ///< --reflatten-threshold T: then re-flatten piece 0 with T both sides
  std::optional<int> reflatten_iterations;  ///< --reflatten-iterations N: then re-flatten with N relaxation iterations
  int frames = 0;                           ///< --frames N: render N frames after the result is ready, then exit
  std::string screenshot;                   ///< --screenshot out.png: the last frame
  std::string export_path;                  ///< --export out.gltf: the result, before exiting
  GltfLayout gltf_layout = GltfLayout::surface;  ///< --gltf-layout 3d|flat|both (glTF exports)
  /// --pattern out.svg|.pdf|.dxf: the result's pattern, before exiting (as `unfurl flatten --pattern`).
  std::string pattern_path;
  /// --seam-allowance MM, --grain DEG, --notch-spacing MM, --sheet-width MM, --spacing MM,
  /// --mirror-pieces, --page a4|letter: the Pattern panel's settings, parsed and refused as `unfurl
  /// flatten` parses them (cli/parse/pattern_values.h).
  PatternSettings pattern;
  int width = 1280, height = 800;           ///< --size WxH (window units)
  std::string texture;                      ///< --texture plain|checker|stripes|grid or an image file ("" : checker)
  double square = 0;                        ///< --square MM: texture square size (0: chosen from the surface's size)
  bool hide_panels = false;                 ///< --hide-panels: no sidebar; the scene gets the whole window
  int msaa = 4;                             ///< --msaa N: samples per pixel, 0..16 (0 or 1: no multisampling)
  /// --NAME VALUE for every option NAME of the method in the registry (e.g. --relaxation centroid,
  /// --max-iterations 50), set on the defaults and checked against the method that will run.
  FlattenOptions options;
  bool help = false;     ///< --help
  bool version = false;  ///< --version
};

/// The method run when --method is not given: geodesic on a built-in surface, catmull on a mesh.
std::string default_method(const ViewerOptions& o);
/// The usage text (the heat fields listed from scalar_fields()).
std::string viewer_usage();

/// Parses argv with the parsers `unfurl` uses (cli/parse: numbers, grids, parameters, curves), so that
/// both refuse the same texts. Throws cli::UsageError or InvalidInput with a one-line message naming
/// the flag for an unknown flag (with a did-you-mean), a missing or malformed value, an unknown
/// surface, method, view or heat field, a formula with a fault (FormulaError naming the statement
/// and column) or singular on its grid, or a method option the method does not take (naming the
/// method and its options, as `unfurl flatten` does) or a value outside its range; and the pattern
/// flags as `unfurl flatten` refuses them: a value that is no number or out of range, a --pattern
/// file that is not .svg, .pdf or .dxf (or in no directory), --page with a --pattern that is not a
/// PDF, and --spacing or --mirror-pieces without --sheet-width. (Unlike `unfurl flatten`, the pattern
/// options need no --pattern: the viewer's pattern view and panel show their effect.)
ViewerOptions parse_viewer_options(int argc, const char* const* argv);

}  // namespace unfurl::viewer
