#include "viewer_options.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <vector>

#include "cli/parse/pattern_values.h"
#include "cli/parse/values.h"
#include "core/analysis/scalar_fields.h"
#include "core/error.h"
#include "core/io/surface_curves_json.h"

namespace unfurl::viewer {
namespace {

ViewerOptions parse(std::vector<const char*> args) {
  args.insert(args.begin(), "unfurl-viewer");
  return parse_viewer_options(static_cast<int>(args.size()), args.data());
}

std::string error_of(std::vector<const char*> args) {
  try {
    parse(std::move(args));
  } catch (const std::exception& e) {  // InvalidInput, or cli::UsageError from the shared parsers
    return e.what();
  }
  return "";
}

TEST(ViewerOptions, ScriptedRunFlagsAreParsed) {
  const ViewerOptions o = parse({"--surface", "torus",
                                 "--param",   "tube=15",
                                 "--grid",    "40x20",
                                 "--method",  "relax",
                                 "--pick",    "u=3",
                                 "--pick",    "v=7",
                                 "--no-auto", "--threshold",
                                 "0.02",      "--heat",
                                 "gauss",     "--click",
                                 "100,200.5", "--frames",
                                 "4",         "--screenshot",
                                 "a.png",     "--export",
                                 "b.gltf",    "--size",
                                 "640x480",   "--texture",
                                 "stripes",   "--square",
                                 "12.5",      "--reflatten-threshold",
                                 "0.1",       "--reflatten-iterations",
                                 "7",         "--hide-panels"});
  EXPECT_EQ(o.surface, "torus");
  EXPECT_EQ(o.params.at("tube"), 15.0);
  EXPECT_EQ(o.nu, 40);
  EXPECT_EQ(o.nv, 20);
  EXPECT_EQ(o.method, "relax");
  ASSERT_EQ(o.picks.size(), 2u);
  EXPECT_EQ(o.picks[1].family, InitialCurve::Family::V);
  EXPECT_FALSE(o.auto_cover);
  EXPECT_EQ(*o.threshold, 0.02);
  EXPECT_EQ(o.view, render::ViewMode::heat);  // --heat implies the heat view
  EXPECT_EQ(*o.heat, "gauss");
  EXPECT_EQ(o.clicks.at(0)[1], 200.5);
  EXPECT_EQ(o.frames, 4);
  EXPECT_EQ(o.width, 640);
  EXPECT_TRUE(o.hide_panels);
  EXPECT_EQ(o.texture, "stripes");
  EXPECT_EQ(o.square, 12.5);
  EXPECT_EQ(*o.reflatten_threshold, 0.1);
  EXPECT_EQ(*o.reflatten_iterations, 7);
  EXPECT_EQ(parse({"mesh.obj", "--view", "pattern"}).mesh_path, "mesh.obj");
}

TEST(ViewerOptions, MeshCurvesClicksAndIsolinesAreParsed) {
  const ViewerOptions o = parse({"mesh.off", "--method", "geodesic", "--pick", "v:1,2,3", "--curve", "p:0,0,0/1,2,3",
                                 "--click", "10,20", "--click", "30,40", "--isolines", "distance", "--isoline-levels",
                                 "7"});
  ASSERT_EQ(o.mesh_picks.size(), 2u);
  EXPECT_EQ(describe_mesh_curve(o.mesh_picks[0]), "v:1,2,3");
  EXPECT_EQ(o.mesh_picks[1].kind, MeshCurve::Kind::Points);
  EXPECT_TRUE(o.picks.empty());
  ASSERT_EQ(o.clicks.size(), 2u);
  EXPECT_EQ(o.clicks[1][0], 30.0);
  EXPECT_EQ(o.isolines, "distance");
  EXPECT_EQ(o.isoline_levels, 7);
  EXPECT_EQ(parse({"--isolines", "gauss"}).isolines, "gauss");
  for (const auto& args : std::vector<std::vector<const char*>>{{"--isolines", "conformal"},  // a face field
                                                                {"--isolines", "gaus"},
                                                                {"--isoline-levels", "0"},
                                                                {"--pick", "v:1"},
                                                                {"--curve", "p:1,2/3,4"}}) {
    try {
      parse(args);
      ADD_FAILURE() << args[0] << " " << args[1] << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_EQ(std::string(e.what()).find(args[0]), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
}

TEST(ViewerOptions, BadFlagsGiveOneLineNamingTheFlag) {
  for (const auto& args : std::vector<std::vector<const char*>>{{"--bogus"},
                                                                {"--surface", "teapot"},
                                                                {"--method", "magic"},
                                                                {"--grid", "10"},
                                                                {"--grid", "1x10"},
                                                                {"--frames", "many"},
                                                                {"--pick", "w=3"},
                                                                {"--view", "sideways"},
                                                                {"--heat", "cold"},
                                                                {"--threshold", "-1"},
                                                                {"--click", "3"},
                                                                {"--screenshot"},
                                                                {"--msaa", "17"},
                                                                {"--msaa", "-1"},
                                                                {"--msaa", "four"},
                                                                {"a.obj", "b.obj"}}) {
    const std::string e = error_of(args);
    EXPECT_FALSE(e.empty()) << args[0];
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_NE(error_of({"--surface", "teapot"}).find("teapot"), std::string::npos);
  EXPECT_NE(error_of({"--bogus"}).find("--bogus"), std::string::npos);
  EXPECT_NE(error_of({"--msaa", "17"}).find("--msaa"), std::string::npos);
}

TEST(ViewerOptions, GltfLayoutAsUnfurlFlattenTakesItForGltfExportsOnly) {
  EXPECT_EQ(parse({"--export", "out.glb"}).gltf_layout, GltfLayout::surface);
  EXPECT_EQ(parse({"--export", "out.glb", "--gltf-layout", "both"}).gltf_layout, GltfLayout::both);
  EXPECT_EQ(parse({"--gltf-layout", "flat", "--export", "out.gltf"}).gltf_layout, GltfLayout::flat);
  EXPECT_NE(error_of({"--export", "out.glb", "--gltf-layout", "side"}).find("'side' is not 3d, flat or both"), std::string::npos);
  EXPECT_NE(error_of({"--export", "out.obj", "--gltf-layout", "flat"}).find("applies to glTF output"), std::string::npos);
  EXPECT_NE(error_of({"--gltf-layout", "flat"}).find("applies to glTF output"), std::string::npos);
}

TEST(ViewerOptions, UnitsApplyToMeshFilesOnly) {
  EXPECT_FALSE(parse({"part.stl"}).units.has_value());
  EXPECT_EQ(parse({"part.stl", "--units", "in"}).units, LengthUnit::in);
  EXPECT_EQ(parse({"--units", "cm", "part.ply"}).units, LengthUnit::cm);
  EXPECT_EQ(error_of({"part.stl", "--units", "inch"}), "--units: unknown unit 'inch' (did you mean in?; units: mm, cm, m, in)");
  EXPECT_EQ(error_of({"--units", "m"}), "--units: applies to mesh files only: the built-in surface cone is in millimetres");
  EXPECT_EQ(error_of({"--surface", "x=u; y=v; z=u*v", "--domain", "0:1,0:1", "--units", "m"}),
            "--units: applies to mesh files only: the formula surface formula is in millimetres (scale it in its "
            "formulas, e.g. by a parameter)");
}

TEST(ViewerOptions, JoinFacesAsUnfurlFlattenTakesItForCadFilesOnly) {
  const ViewerOptions o = parse({"part.step", "--join-faces", "0,1/3,4,5"});
  EXPECT_FALSE(o.join_faces.all);
  EXPECT_EQ(o.join_faces.groups, (std::vector<std::vector<int>>{{0, 1}, {3, 4, 5}}));
  EXPECT_TRUE(parse({"--join-faces", "all", "part.igs"}).join_faces.all);
  EXPECT_EQ(error_of({"part.stl", "--join-faces", "all"}),
            "--join-faces: applies to CAD files (.step, .stp, .iges, .igs) only, not to part.stl");
  EXPECT_NE(error_of({"part.step", "--join-faces", "0,1/1,2"}).find("--join-faces: face 1 is given twice"),
            std::string::npos);
  EXPECT_NE(error_of({"part.step", "--join-faces", "0"}).find("has one face: a join needs two or more"),
            std::string::npos);
  EXPECT_NE(error_of({"part.step", "--join-faces", "0,x"}).find("'x' in '0,x' is not a face number"),
            std::string::npos);
}

TEST(ViewerOptions, MsaaDefaultsToFourAndTakesZeroToSixteen) {
  const char* none[] = {"unfurl-viewer"};
  EXPECT_EQ(parse_viewer_options(1, none).msaa, 4);
  const char* off[] = {"unfurl-viewer", "--msaa", "0"};
  EXPECT_EQ(parse_viewer_options(3, off).msaa, 0);
  const char* many[] = {"unfurl-viewer", "--msaa", "16"};
  EXPECT_EQ(parse_viewer_options(3, many).msaa, 16);
}

TEST(ViewerOptions, UsageListsEveryHeatField) {
  const std::string u = viewer_usage();
  const size_t at = u.find("Heat fields: ");
  ASSERT_NE(at, std::string::npos);
  const std::string line = u.substr(at + 13, u.find('\n', at) - at - 13);
  std::string expect;
  for (const FieldInfo& f : scalar_fields()) expect += (expect.empty() ? "" : ", ") + f.name;
  EXPECT_EQ(line, expect + ".");
  EXPECT_NE(u.find("--msaa"), std::string::npos);
}

// The viewer and `unfurl` share one parser (cli/parse): every value the command line refuses, the
// viewer refuses too (the viewer once took --param k=nan and --grid 0x10x10).
TEST(ViewerOptions, RefusesEveryValueTheCommandLineRefuses) {
  const std::vector<std::string> bad_numbers = {"nan", "inf", "-inf", "0x10",  "1e999", "",
                                                "1,5", " 3",  "3 ",   "1.5.2", "e3"};
  for (const std::string& t : bad_numbers) {
    EXPECT_THROW(cli::parse_number(t, "--threshold"), std::exception) << t;
    const std::string kv = "radius=" + t;
    EXPECT_NE(error_of({"--param", kv.c_str()}), "") << kv;
    EXPECT_NE(error_of({"--threshold", t.c_str()}), "") << t;
    EXPECT_NE(error_of({"--square", t.c_str()}), "") << t;
  }
  const std::vector<std::string> bad_grids = {"1x10", "10", "10x", "x10", "0x10x10", "20001x4", "-3x4", "4x+4", "axb"};
  for (const std::string& g : bad_grids) {
    EXPECT_THROW(cli::parse_grid(g), std::exception) << g;
    EXPECT_NE(error_of({"--grid", g.c_str()}), "") << g;
  }
  EXPECT_NE(error_of({"--param", "radius", "--surface", "sphere"}), "");
  EXPECT_NE(error_of({"--param", "radius=1", "--param", "radius=2"}).find("given twice"), std::string::npos);
  EXPECT_NE(error_of({"--param", "radius=nan"}).find("not a finite number"), std::string::npos);
  EXPECT_THROW(cli::parse_params({"radius=0x10"}), std::exception);
  for (const char* c : {"w=3", "u=", "u=3:9", "auto"}) EXPECT_NE(error_of({"--pick", c}), "") << c;
}

TEST(ViewerOptions, SuggestsTheNearestNameAndPrintsItsVersion) {
  EXPECT_NE(error_of({"--surface", "con"}).find("did you mean cone?"), std::string::npos);
  EXPECT_NE(error_of({"--method", "geodesc"}).find("did you mean geodesic?"), std::string::npos);
  EXPECT_NE(error_of({"--heat", "gaus"}).find("did you mean gauss?"), std::string::npos);
  EXPECT_NE(error_of({"--screenshoot", "a.png"}).find("did you mean --screenshot?"), std::string::npos);
  EXPECT_TRUE(parse({"--version"}).version);
}

TEST(ViewerOptions, TakesTheMethodsRegistryOptionsAsUnfurlFlattenDoes) {
  const ViewerOptions o = parse({"--surface", "shoe-last", "--method", "relax", "--relaxation", "centroid",
                                 "--max-iterations", "50", "--threshold-left", "0.01", "--auto-rule", "least-kg"});
  EXPECT_EQ(o.options.relax.relaxation, RelaxOptions::Relaxation::Centroid);
  EXPECT_EQ(o.options.relax.max_iterations, 50);
  EXPECT_EQ(o.options.pieces.grow.threshold_left, 0.01);
  EXPECT_EQ(o.options.pieces.rule, AutoRule::LeastGeodesicCurvature);
  // Order does not matter: the option is checked against the method given after it.
  EXPECT_EQ(parse({"--max-iterations", "7", "--method", "arap"}).options.arap.max_iterations, 7);
  // An option the method does not take is an error naming the method, as in `unfurl flatten`;
  // the default method (geodesic on a surface, catmull on a mesh) is the one checked.
  EXPECT_NE(error_of({"--relaxation", "centroid"}).find("not an option of method geodesic"), std::string::npos);
  EXPECT_NE(error_of({"mesh.obj", "--max-iterations", "3"}).find("not an option of method catmull"), std::string::npos);
  EXPECT_NE(error_of({"--method", "relax", "--relaxation", "jacobi"}).find("is not one of centroid|energy"),
            std::string::npos);
  EXPECT_NE(error_of({"--method", "relax", "--max-iterations", "-1"}).find("not an integer in"), std::string::npos);
  EXPECT_NE(error_of({"--method", "relax", "--omega", "nan"}).find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of({"--method", "relax", "--max-iterations"}).find("needs a value"), std::string::npos);
  EXPECT_NE(error_of({"--relaxaton", "energy"}).find("did you mean --relaxation?"), std::string::npos);
}

// --cuts as `unfurl flatten --cuts` takes it (cli/flatten_run.cpp): the curves file is read while
// parsing (its faults named by the file), refused on a parametric surface with the command line's
// words; the curve tool's scripted flags parse and are checked.
TEST(ViewerOptions, CutsAndTheCurveToolAsTheCommandLineTakesThem) {
  const std::string path = (std::filesystem::temp_directory_path() / "unfurl_viewer_options_cuts.json").string();
  SurfaceCurveSet set;
  set.vertex_count = 4;
  set.curves.push_back({"seam", false, {SurfacePoint::at_vertex(0), SurfacePoint::on_edge(1, 2, 0.25)}});
  write_surface_curves(path, set);
  const ViewerOptions o = parse({"mesh.off", "--cuts", path.c_str(), "--method", "lscm"});
  ASSERT_TRUE(o.cuts);
  EXPECT_EQ(o.cuts_path, path);
  EXPECT_EQ(o.cuts->vertex_count, 4);
  ASSERT_EQ(o.cuts->curves.size(), 1u);
  EXPECT_EQ(o.cuts->curves[0].name, "seam");
  EXPECT_EQ(o.cuts->curves[0].points[1].t, 0.25);
  // A surface is cut as its grid's mesh, as on the command line: the file is read the same.
  const ViewerOptions on_surface = parse({"--surface", "sphere", "--cuts", path.c_str(), "--method", "arap"});
  ASSERT_TRUE(on_surface.cuts);
  EXPECT_EQ(on_surface.cuts->vertex_count, 4);
  EXPECT_EQ(error_of({"part.step", "--cuts", path.c_str()}),
            "--cuts " + path + ": part.step: curves are drawn on mesh files and sampled surfaces, not on CAD files");
  const std::string missing = path + ".missing";
  EXPECT_NE(error_of({"mesh.off", "--cuts", missing.c_str()}).find(missing), std::string::npos);
  std::ofstream(path) << "{\"format\": \"unfurl-curves\", \"version\": 1, \"vertex_count\": 4, \"curves\": [], \"colour\": 1}";
  const std::string unknown = error_of({"mesh.off", "--cuts", path.c_str()});
  EXPECT_EQ(unknown.find(path), 0u) << unknown;
  EXPECT_EQ(unknown.find('\n'), std::string::npos);
  std::filesystem::remove(path);

  const ViewerOptions t = parse({"mesh.off", "--curve-tool", "--click", "1,2", "--close-curve", "--cut-curves",
                                 "--max-deviation", "2.5", "--balance", "0.3", "--save-curves", "out.json"});
  EXPECT_TRUE(t.curve_tool && t.close_curve && t.cut_curves);
  EXPECT_EQ(*t.max_deviation, 2.5);
  EXPECT_EQ(*t.balance, 0.3);
  EXPECT_EQ(t.save_curves, "out.json");
  EXPECT_FALSE(t.monotone);  // as `unfurl curve smooth`: off unless asked
  EXPECT_TRUE(parse({"mesh.off", "--curve-tool", "--monotone"}).monotone);
  EXPECT_NE(viewer_usage().find("[--monotone]"), std::string::npos);
  for (const auto& args : std::vector<std::vector<const char*>>{{"--max-deviation", "0"},
                                                                {"--max-deviation", "nan"},
                                                                {"--balance", "1"},
                                                                {"--balance", "-0.1"}}) {
    const std::string e = error_of(args);
    EXPECT_EQ(e.find(args[0]), 0u) << e;
  }
  EXPECT_EQ(error_of({"mesh.off", "--close-curve"}), "--close-curve: needs --curve-tool");
  EXPECT_NE(viewer_usage().find("--cuts CURVES.json"), std::string::npos);
}

}  // namespace
}  // namespace unfurl::viewer

namespace unfurl::viewer {
namespace {

// --free sets the free iteration (as `unfurl curve smooth --free`), off unless asked, and excludes
// --monotone in either order.
TEST(ViewerOptions, FreeSetsTheFreeIterationAndExcludesMonotone) {
  EXPECT_FALSE(parse({"mesh.off", "--curve-tool"}).free);
  const ViewerOptions f = parse({"mesh.off", "--curve-tool", "--free"});
  EXPECT_TRUE(f.free);
  EXPECT_FALSE(f.monotone);
  EXPECT_NE(viewer_usage().find("[--free]"), std::string::npos);
  EXPECT_EQ(error_of({"mesh.off", "--curve-tool", "--monotone", "--free"}).find("--free"), 0u);
  EXPECT_EQ(error_of({"mesh.off", "--curve-tool", "--free", "--monotone"}).find("--monotone"), 0u);
}

}  // namespace
}  // namespace unfurl::viewer

namespace unfurl::viewer {
namespace {

// The pattern flags (issue 15, part 4) as `unfurl flatten` takes them, through the parsers they
// share (cli/parse/pattern_values.h): the same values set, the same texts refused with the same line.
TEST(ViewerOptions, PatternFlagsAreParsedAsUnfurlFlattenParsesThem) {
  const ViewerOptions o = parse({"--seam-allowance", "6", "--grain", "-30", "--notch-spacing", "25", "--sheet-width",
                                 "450", "--spacing", "3", "--mirror-pieces", "--page", "letter", "--pattern", "out.pdf"});
  EXPECT_EQ(o.pattern.allowance_mm, 6);
  EXPECT_EQ(o.pattern.grain_deg, -30);
  EXPECT_EQ(o.pattern.notch_spacing_mm, 25);
  EXPECT_EQ(o.pattern.sheet_width_mm, 450);
  EXPECT_EQ(o.pattern.spacing_mm, 3);
  EXPECT_TRUE(o.pattern.mirror_pieces);
  EXPECT_TRUE(o.pattern.layout_options().mirror_pieces);
  EXPECT_EQ(o.pattern.page, PaperSize::letter);
  EXPECT_EQ(o.pattern_path, "out.pdf");
  const ViewerOptions d = parse({});
  EXPECT_EQ(d.pattern, PatternSettings{});  // none given: the command line's defaults
  EXPECT_EQ(d.pattern.notch_spacing_mm, 50);
  EXPECT_EQ(d.pattern.spacing_mm, 5);
  EXPECT_FALSE(d.pattern.mirror_pieces);  // pieces are mirrored only when asked
}

TEST(ViewerOptions, RefusesThePatternValuesTheCommandLineRefuses) {
  // (flag, text, what the command line says): the line of the shared parser, word for word.
  const std::vector<std::array<const char*, 2>> bad = {
      {"--seam-allowance", "-1"}, {"--seam-allowance", "nan"}, {"--notch-spacing", "0"}, {"--notch-spacing", "-5"},
      {"--sheet-width", "0"},     {"--sheet-width", "1e999"},  {"--spacing", "-1"},       {"--grain", "inf"},
      {"--grain", "0x10"},        {"--page", "a3"}};
  for (const auto& [flag, text] : bad) {
    std::string cli_error;
    try {
      const std::string f = flag;
      if (f == "--seam-allowance") cli::parse_seam_allowance(text);
      if (f == "--notch-spacing") cli::parse_notch_spacing(text);
      if (f == "--sheet-width") cli::parse_sheet_width(text);
      if (f == "--spacing") cli::parse_spacing(text);
      if (f == "--grain") cli::parse_grain(text);
      if (f == "--page") cli::parse_page(text);
    } catch (const std::exception& e) {
      cli_error = e.what();
    }
    ASSERT_NE(cli_error, "") << flag << " " << text;
    const std::vector<const char*> args = {flag, text, "--sheet-width", "500"};
    EXPECT_EQ(error_of(std::string(flag) == "--sheet-width" ? std::vector<const char*>{flag, text}
                                                          : args),
              cli_error)
        << flag << " " << text;
  }
  // The combinations `unfurl flatten` refuses, with its lines.
  EXPECT_EQ(error_of({"--spacing", "5"}), "--spacing needs --sheet-width");
  EXPECT_EQ(error_of({"--mirror-pieces"}), "--mirror-pieces needs --sheet-width");
  EXPECT_EQ(error_of({"--page", "a4", "--pattern", "x.svg"}), "--page tiles a PDF: give --pattern FILE.pdf");
  EXPECT_NE(error_of({"--pattern", "x.png"}).find(".svg, .pdf or .dxf"), std::string::npos);
  EXPECT_NE(error_of({"--pattern", "/no/such/folder/x.svg"}), "");
  EXPECT_NE(error_of({"--seam-allowance"}).find("needs a value"), std::string::npos);
}

}  // namespace
}  // namespace unfurl::viewer
