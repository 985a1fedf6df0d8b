#include "viewer_options.h"

#include <tuple>

#include "cli/parse/did_you_mean.h"
#include "cli/parse/output_file.h"
#include "cli/parse/pattern_values.h"
#include "cli/parse/usage_error.h"
#include "cli/parse/values.h"
#include "core/analysis/scalar_fields.h"
#include "core/error.h"
#include "core/flatten/registry.h"
#include "core/cad/cad_file_name.h"
#include "core/io/mesh_file.h"
#include "core/io/surface_curves_json.h"
#include <fstream>
#include <sstream>

#include "core/surface/builtin_surfaces.h"
#include "core/surface/formula/surface_formula.h"
#include "flatten_job.h"
#include "core/surface/regular_samples.h"
#include "field_isolines.h"

namespace unfurl::viewer {

namespace {

[[noreturn]] void bad(const std::string& flag, const std::string& why) { throw InvalidInput(error_message(flag, why)); }

// The shared parsers (cli/parse, as `unfurl` uses), with the viewer's own ranges.
double number(const std::string& flag, const std::string& text) { return cli::parse_number(text, flag); }

int integer(const std::string& flag, const std::string& text, int lo, int hi) {
  return cli::parse_integer(text, flag, lo, hi);
}

std::vector<std::string> known_flags() {
  std::vector<std::string> flags = {"--help",
                                    "--version",
                                    "--frames",
                                    "--screenshot",
                                    "--export",
                                    "--gltf-layout",
                                    "--surface",
                                    "--param",
                                    "--grid",
                                    "--join-faces",
                                    "--method",
                                    "--units",
                                    "--pick",
                                    "--curve",
                                    "--cuts",
                                    "--curve-tool",
                                    "--close-curve",
                                    "--cut-curves",
                                    "--max-deviation",
                                    "--balance",
                                    "--monotone",
                                    "--free",
                                    "--save-curves",
                                    "--isolines",
                                    "--isoline-levels",
                                    "--no-auto",
                                    "--threshold",
                                    "--view",
                                    "--heat",
                                    "--click",
                                    "--size",
                                    "--reflatten-threshold",
                                    "--reflatten-iterations",
                                    "--texture",
                                    "--square",
                                    "--hide-panels",
                                    "--msaa",
                                    "--domain",
                                    "--type-formula",
                                    "--pattern",
                                    "--seam-allowance",
                                    "--grain",
                                    "--notch-spacing",
                                    "--sheet-width",
                                    "--spacing",
                                    "--mirror-pieces",
                                    "--page"};
  for (const std::string& n : all_option_names()) flags.push_back("--" + n);
  return flags;
}

// Whether `flag` ("--name") is an option of some method in the registry.
bool is_method_option(const std::string& flag) {
  if (flag.size() < 3 || flag.compare(0, 2, "--") != 0) return false;
  for (const std::string& n : all_option_names())
    if (flag.compare(2, std::string::npos, n) == 0) return true;
  return false;
}

}  // namespace

std::string viewer_usage() {
  std::string fields;
  for (const FieldInfo& f : scalar_fields()) fields += (fields.empty() ? "" : ", ") + f.name;
  return "usage: unfurl-viewer [mesh.obj|.off|.gltf|.glb|.stl|.ply|part.step|.iges] [--join-faces G]\n"
         "                     [--units mm|cm|m|in] [--surface S]\n"
         "                     [--param k=v] [--grid NUxNV] [--domain U0:U1,V0:V1] [--type-formula TEXT]\n"
         "                     [--method M] [--pick u=I|v=J|v:I,J,..|p:X,Y,Z/..]... [--no-auto] [--threshold T]\n"
         "                     [--view catmull|flat|split|pattern|heat] [--heat FIELD] [--click X,Y]...\n"
         "                     [--isolines FIELD|distance] [--isoline-levels N] [--cuts CURVES.json]\n"
         "                     [--curve-tool [--close-curve] [--cut-curves] [--save-curves FILE]]\n"
         "                     [--max-deviation D] [--balance B] [--monotone] [--free]\n"
         "                     [--frames N] [--screenshot out.png] [--export out.gltf [--gltf-layout 3d|flat|both]]\n"
         "                     [--size WxH]\n"
         "                     [--reflatten-threshold T] [--reflatten-iterations N]\n"
         "                     [--texture plain|checker|stripes|grid|image.png] [--square MM] [--hide-panels]\n"
         "                     [--msaa N] [--version] [--OPTION VALUE]...\n"
         "                     [--pattern out.svg|.pdf|.dxf] [--seam-allowance MM] [--grain DEG]\n"
         "                     [--notch-spacing MM] [--sheet-width MM [--spacing MM] [--mirror-pieces]]\n"
         "                     [--page a4|letter]\n"
         "Without a mesh, shows a built-in surface (default cone) flattened with geodesic; --surface also\n"
         "takes formulas 'x=F; y=F; z=F; domain=U0:U1,V0:V1' or a .surface file, edited in the formula\n"
         "box (--type-formula TEXT types TEXT, or a .surface file's text, there once the first result is\n"
         "shown, and prints whether it compiled and how often it re-sampled). A mesh file's\n"
         "coordinates are millimetres (glTF's metres) unless --units says otherwise (mm, cm, m, in).\n"
         "A CAD file (STEP or IGES) is flattened face by face as `unfurl flatten` does (--grid per face,\n"
         "default 65x65); --join-faces all|0,1/3,4 joins faces that share edges into one piece each.\n"
         "--pick grows a piece around an isoparametric (as clicking it does) or, on a mesh file, around a\n"
         "vertex path v:I,J,... or points p:X,Y,Z/... joined by shortest edge paths (as `unfurl flatten\n"
         "--curve` takes them; --curve is the same flag); the rest is covered automatically unless --no-auto. --heat FIELD shows the field as a heat map, on the flat pieces\n"
         "with --view pattern.\n"
         "--isolines FIELD draws N (--isoline-levels, default 10) isolines of a vertex field on the surface,\n"
         "or of the geodesic distance from the selected (last picked) piece's initial curve.\n"
         "--cuts CURVES.json cuts the mesh (a surface: its grid's mesh, as `unfurl sample --out X.obj`\n"
         "writes it) along the curves of the file, as `unfurl flatten --cuts` does, flattens the pieces with\n"
         "the method (one that takes meshes) and shows the curves in the curve tool.\n"
         "--curve-tool turns the curve tool on: the --click points draw a seam curve on the surface (joined by\n"
         "shortest paths), closed with --close-curve, smoothed within --max-deviation D mm (default 1) with\n"
         "closeness --balance B in [0, 1) (default 0), the turning never rising from step to step (--monotone:\n"
         "every step one sweep; --free: the free iteration, whose turning can rise), as `unfurl curve smooth`\n"
         "takes them; --cut-curves then\n"
         "cuts along the tool's curves and flattens the pieces, --save-curves FILE writes them at the end.\n"
         "--click X,Y clicks window position (X, Y) once the first result is ready (repeatable: on a mesh\n"
         "file the clicked vertices make one curve, which grows a piece after the last click); then\n"
         "--reflatten-* changes the first piece's thresholds or the relaxation's iterations and\n"
         "re-flattens (as dragging a slider does), printing how the GPU buffers were updated. --frames N\n"
         "renders N frames after the result is ready and exits 0 (1 if loading or flattening failed);\n"
         "--screenshot saves the last frame as PNG, --export writes the flattened mesh (glTF: with the texture\n"
         "shown, the checker or the image at its square, and the layout of --gltf-layout, as `unfurl flatten\n"
         "--texture --gltf-layout` write them). --msaa N sets the\n"
         "samples per pixel for antialiasing (default 4; 0 or 1: none, which saves 20-50 ms per frame on a\n"
         "software renderer such as llvmpipe; clamped to what the GPU offers).\n"
         "--seam-allowance, --grain, --notch-spacing, --sheet-width, --spacing, --mirror-pieces and --page set the\n"
         "Pattern panel as `unfurl flatten` takes them (the pattern view shows the pieces in the pattern's\n"
         "layout with grain lines and notches); --pattern writes the pattern before exiting.\n"
         "--OPTION VALUE sets an option of the method, as `unfurl flatten` takes it (e.g. --relaxation\n"
         "centroid, --max-iterations 50; `unfurl help flatten` lists them).\n"
         "Mouse and keys: left drag orbits (pans in the pattern view), right drag pans, the wheel zooms,\n"
         "a click picks the isoparametric under the cursor (on a mesh file: adds the vertex under it to\n"
         "the curve being drawn; the last vertex again, or Enter, grows the piece; the first one closes\n"
         "the curve; Escape drops it); with the curve tool on, on a mesh file or a surface, a click adds\n"
         "the surface point under it (a pale line previews the path it adds), Backspace removes the last\n"
         "point, C closes the curve, Enter ends it; R resets the view, Ctrl+Q quits.\n"
         "Heat fields: " +
         fields + ".\n";
}

std::string default_method(const ViewerOptions& o) { return o.mesh_path.empty() ? "geodesic" : "catmull"; }

ViewerOptions parse_viewer_options(int argc, const char* const* argv) {
  ViewerOptions o;
  bool view_given = false;
  bool join_given = false;
  bool spacing_given = false;
  bool gltf_layout_given = false;
  std::vector<std::string> params;
  std::vector<std::pair<std::string, std::string>> method_flags;  // (name without "--", value text)
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) bad(a, "needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--version") {
      o.version = true;
    } else if (a == "--frames") {
      o.frames = integer(a, value(), 0, 1000000);
    } else if (a == "--screenshot") {
      o.screenshot = value();
    } else if (a == "--export") {
      o.export_path = value();
    } else if (a == "--gltf-layout") {
      const std::string v = value();
      const auto layout = gltf_layout_from_name(v);
      if (!layout) bad(a, "'" + v + "' is not 3d, flat or both");
      o.gltf_layout = *layout;
      gltf_layout_given = true;
    } else if (a == "--pattern") {
      o.pattern_path = value();
      cli::OutputSet probe;  // its extension and directory, as `unfurl flatten --pattern` checks them
      probe.declare(a, o.pattern_path, cli::OutputKind::pattern);
    } else if (a == "--seam-allowance") {
      o.pattern.allowance_mm = cli::parse_seam_allowance(value());
    } else if (a == "--grain") {
      o.pattern.grain_deg = cli::parse_grain(value());
    } else if (a == "--notch-spacing") {
      o.pattern.notch_spacing_mm = cli::parse_notch_spacing(value());
    } else if (a == "--sheet-width") {
      o.pattern.sheet_width_mm = cli::parse_sheet_width(value());
    } else if (a == "--spacing") {
      o.pattern.spacing_mm = cli::parse_spacing(value());
      spacing_given = true;
    } else if (a == "--mirror-pieces") {
      o.pattern.mirror_pieces = true;
    } else if (a == "--page") {
      o.pattern.page = cli::parse_page(value()) == "a4" ? PaperSize::a4 : PaperSize::letter;
    } else if (a == "--units") {
      o.units = cli::parse_length_unit(value(), a);
    } else if (a == "--surface") {
      o.surface = value();
      if (is_surface_formula_text(o.surface)) {
        o.formula = o.surface;
      } else if (is_surface_file_name(o.surface)) {
        std::ifstream in(o.surface, std::ios::binary);
        if (!in) throw IoError(error_message(o.surface, "cannot open the surface file"));
        std::ostringstream text;
        text << in.rdbuf();
        o.formula = text.str();
      } else {
        cli::require_known(a, "surface", o.surface, builtin_surface_names());
      }
    } else if (a == "--domain") {
      o.domain = value();
    } else if (a == "--type-formula") {
      o.type_formula = value();
      if (is_surface_file_name(o.type_formula)) {  // the file's text is typed
        std::ifstream in(o.type_formula, std::ios::binary);
        if (!in) throw IoError(error_message(o.type_formula, "cannot open the surface file"));
        std::ostringstream text;
        text << in.rdbuf();
        o.type_formula = text.str();
      }
    } else if (a == "--param") {
      params.push_back(value());
      o.params = cli::parse_params(params);  // as `unfurl --param`: decimal and finite, each name once
    } else if (a == "--grid") {
      std::tie(o.nu, o.nv) = cli::parse_grid(value(), a);
    } else if (a == "--join-faces") {
      o.join_faces = cli::parse_face_groups(value());
      join_given = true;
    } else if (a == "--method") {
      o.method = value();
      std::vector<std::string> names;
      for (const MethodInfo& m : flatten_methods()) names.push_back(m.name);
      cli::require_known(a, "method", o.method, names);
    } else if (a == "--pick" || a == "--curve") {
      InitialCurve c;
      const std::string s = value();
      if (is_mesh_curve_text(s)) {
        try {
          o.mesh_picks.push_back(parse_mesh_curve(s));
        } catch (const InvalidInput& e) {
          bad(a, e.what());
        }
      } else if (!cli::parse_curve(s, c, a) || c.from != 0 || c.to != -1) {
        bad(a, "'" + s + "' is not u=I, v=J, v:I,J,... or p:X,Y,Z/X,Y,Z");
      } else {
        o.picks.push_back(c);
      }
    } else if (a == "--cuts") {
      o.cuts_path = value();
    } else if (a == "--curve-tool") {
      o.curve_tool = true;
    } else if (a == "--close-curve") {
      o.close_curve = true;
    } else if (a == "--cut-curves") {
      o.cut_curves = true;
    } else if (a == "--max-deviation") {
      o.max_deviation = number(a, value());
      if (!(*o.max_deviation > 0)) bad(a, "must be positive");
    } else if (a == "--balance") {
      o.balance = number(a, value());
      if (!(*o.balance >= 0 && *o.balance < 1)) bad(a, "must be in [0, 1)");
    } else if (a == "--monotone") {
      o.monotone = true;
      if (o.free) bad(a, "--free is given too: choose one");
    } else if (a == "--free") {
      o.free = true;
      if (o.monotone) bad(a, "--monotone is given too: choose one");
    } else if (a == "--save-curves") {
      o.save_curves = value();
    } else if (a == "--isolines") {
      o.isolines = value();
      std::vector<std::string> names = {kDistanceField};
      for (const FieldInfo& f : scalar_fields())
        if (f.location == FieldLocation::vertex) names.push_back(f.name);
      cli::require_known(a, "vertex field", o.isolines, names);
    } else if (a == "--isoline-levels") {
      o.isoline_levels = integer(a, value(), 1, 100);
    } else if (a == "--no-auto") {
      o.auto_cover = false;
    } else if (a == "--threshold") {
      o.threshold = number(a, value());
      if (!(*o.threshold >= 0)) bad(a, "must not be negative");
    } else if (a == "--view") {
      const std::string v = value();
      bool found = false;
      for (render::ViewMode m : {render::ViewMode::catmull, render::ViewMode::flat, render::ViewMode::split,
                                 render::ViewMode::pattern, render::ViewMode::heat}) {
        if (v == render::view_mode_name(m)) {
          o.view = m;
          found = true;
        }
      }
      if (!found) cli::require_known(a, "view", v, {"catmull", "flat", "split", "pattern", "heat"});
      view_given = true;
    } else if (a == "--heat") {
      const std::string v = value();
      std::vector<std::string> names;
      for (const FieldInfo& f : scalar_fields()) names.push_back(f.name);
      cli::require_known(a, "field", v, names);
      o.heat = v;
    } else if (a == "--click") {
      const auto [x, y] = cli::parse_number_pair(value(), a);
      o.clicks.push_back(std::array<double, 2>{x, y});
    } else if (a == "--size") {
      std::tie(o.width, o.height) = cli::parse_size(value(), a, 1, 16384);
    } else if (a == "--reflatten-threshold") {
      o.reflatten_threshold = number(a, value());
      if (!(*o.reflatten_threshold >= 0)) bad(a, "must not be negative");
    } else if (a == "--reflatten-iterations") {
      o.reflatten_iterations = integer(a, value(), 0, 100000);
    } else if (a == "--texture") {
      o.texture = value();
    } else if (a == "--square") {
      o.square = number(a, value());
      if (!(o.square > 0)) bad(a, "must be positive");
    } else if (a == "--hide-panels") {
      o.hide_panels = true;
    } else if (a == "--msaa") {
      o.msaa = integer(a, value(), 0, 16);
    } else if (is_method_option(a)) {
      method_flags.emplace_back(a.substr(2), value());
    } else if (!a.empty() && a[0] == '-') {
      bad(a, "unknown option" + cli::did_you_mean(a, known_flags()) + " (see --help)");
    } else if (o.mesh_path.empty()) {
      o.mesh_path = a;
    } else {
      bad(a, "only one mesh file can be shown");
    }
  }
  if (o.heat && !view_given) o.view = render::ViewMode::heat;
  if (join_given && !is_cad_file_name(o.mesh_path))
    bad("--join-faces", "applies to CAD files (.step, .stp, .iges, .igs) only, not to " +
                            (o.mesh_path.empty() ? o.surface : o.mesh_path));
  if (gltf_layout_given && !(mesh_file_extension(o.export_path) == ".gltf" || mesh_file_extension(o.export_path) == ".glb"))
    throw cli::UsageError("--gltf-layout applies to glTF output: give --export FILE.glb or FILE.gltf");
  // The pattern flags' combinations, refused as `unfurl flatten` refuses them.
  if (spacing_given && !o.pattern.sheet_width_mm) throw cli::UsageError("--spacing needs --sheet-width");
  if (o.pattern.mirror_pieces && !o.pattern.sheet_width_mm) throw cli::UsageError("--mirror-pieces needs --sheet-width");
  if (o.pattern.page && !o.pattern_path.empty() && mesh_file_extension(o.pattern_path) != ".pdf")
    throw cli::UsageError("--page tiles a PDF: give --pattern FILE.pdf");
  if (!o.domain.empty() && o.formula.empty()) bad("--domain", "applies to formula surfaces only, not to " + o.surface);
  if (!o.formula.empty()) {  // a fault in the formula or a singular grid: one line now, not a window later
    const SurfaceSpec spec{"formula", o.params, o.nu, o.nv, o.formula, o.domain};
    const SurfacePtr s = make_spec_surface(spec);
    const auto [nu, nv] = spec_grid(spec, *s);
    require_regular_samples(*s, nu, nv);
    o.surface = s->name();
  }
  if (!o.cuts_path.empty() && is_cad_file_name(o.mesh_path))  // as `unfurl flatten` refuses it (cli/input_source.cpp)
    throw cli::UsageError("--cuts " + o.cuts_path + ": " + o.mesh_path +
                          ": curves are drawn on mesh files and sampled surfaces, not on CAD files");
  if (!o.cuts_path.empty()) o.cuts = read_surface_curves(o.cuts_path);  // IoError / InvalidInput naming the file
  if ((o.close_curve || o.cut_curves || !o.save_curves.empty()) && !o.curve_tool)
    bad(o.close_curve ? "--close-curve" : o.cut_curves ? "--cut-curves" : "--save-curves", "needs --curve-tool");
  if (o.units && o.mesh_path.empty() && !o.help && !o.version)
    bad("--units", o.formula.empty()
                       ? "applies to mesh files only: the built-in surface " + o.surface + " is in millimetres"
                       : "applies to mesh files only: the formula surface " + o.surface +
                             " is in millimetres (scale it in its formulas, e.g. by a parameter)");
  // The method's own options, as `unfurl flatten` takes them: checked against the method that will
  // run (the default one when --method is not given), so an option it ignores is an error.
  const MethodInfo& method = find_method(o.method.empty() ? default_method(o) : o.method);
  for (const auto& [name, text] : method_flags) set_method_option(method, name, text, o.options);
  return o;
}

}  // namespace unfurl::viewer
