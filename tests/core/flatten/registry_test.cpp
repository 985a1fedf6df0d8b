#include "core/flatten/registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/grid/last_regions.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl {
namespace {

// Every grid method on every built-in surface, automatic cover with the default threshold: every
// quad flattened exactly once (all triangles present), finite coordinates, no flipped triangle.
class EverySurfaceAndMethod : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(EverySurfaceAndMethod, CoversTheWholeGridWithFiniteUnflippedPieces) {
  const auto& [surface, method] = GetParam();
  const SampledGrid g = sample_grid(*make_builtin_surface(surface), 25, 17);
  FlattenOptions o;
  o.pieces.grow = {0.05, 0.05};
  const Flattening f = flatten_grid(g, method, o);
  const TriMesh f_mesh = assembled_mesh(f);
  EXPECT_EQ(f_mesh.num_faces(), triangulate_grid(g).rows()) << "every triangle of the grid, once";
  EXPECT_TRUE(f_mesh.UV.allFinite());
  EXPECT_GE(f.num_pieces, 1);
  EXPECT_EQ(f.piece.size(), f_mesh.num_faces());
  EXPECT_EQ(f.piece.maxCoeff() + 1, f.num_pieces);
  const DistortionSummary s = summarize_distortion(f_mesh, {.normalise_area = !f.uv_scale_is_physical});
  EXPECT_EQ(s.flipped, 0) << surface << " " << method;
  EXPECT_TRUE(std::isfinite(s.conformal.mean));
}

std::vector<std::string> grid_methods() {
  std::vector<std::string> m;
  for (const MethodInfo& info : flatten_methods())
    if (info.grids) m.push_back(info.name);
  return m;
}

INSTANTIATE_TEST_SUITE_P(All, EverySurfaceAndMethod,
                         ::testing::Combine(::testing::ValuesIn(builtin_surface_names()),
                                            ::testing::ValuesIn(grid_methods())),
                         [](const auto& info) {
                           std::string n = std::get<0>(info.param) + "_" + std::get<1>(info.param);
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(Methods, UnknownMethodAndMeshOnlyLimitsAreErrors) {
  EXPECT_THROW(find_method("lscm-someday"), InvalidInput);
  TriMesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  m.F.resize(1, 3);
  m.F << 0, 1, 2;
  EXPECT_THROW(flatten_mesh(m, "revolution"), InvalidInput);  // a grid method
  EXPECT_EQ(flatten_mesh(m, "geodesic").num_pieces, 1);       // the first seed on meshes (issue 13)
  EXPECT_THROW(flatten_mesh(m, "catmull"), InvalidInput);     // no texture coordinates
}

TEST(LastRegions, ThreePiecesSoleInteriorExterior) {
  const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), 41, 25);
  for (const char* method : {"geodesic", "relax"}) {
    const Flattening f = flatten_last_regions(g, method);
    const TriMesh f_mesh = assembled_mesh(f);
    EXPECT_EQ(f.num_pieces, 3);
    EXPECT_EQ(f_mesh.num_faces(), triangulate_grid(g).rows());
    EXPECT_EQ(summarize_distortion(f_mesh).flipped, 0) << method;
  }
  EXPECT_THROW(last_region_rects(sample_grid(*make_builtin_surface("cone"), 9, 9)), InvalidInput);
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

// Every option of every method: its default is allowed, prints and parses back to itself, and a
// value outside its range is refused naming the option.
TEST(Registry, EveryOptionRoundTripsItsDefaultAndRefusesValuesOutsideItsRange) {
  const FlattenOptions defaults;
  for (const MethodInfo& m : flatten_methods())
    for (const MethodOption& o : m.options) {
      const double v = o.get(defaults);
      EXPECT_TRUE(o.allows(v)) << m.name << " --" << o.name;
      FlattenOptions parsed;
      set_method_option(m, o.name, o.format(defaults), parsed);
      EXPECT_EQ(o.get(parsed), v) << m.name << " --" << o.name;
      EXPECT_FALSE(o.help.empty()) << m.name << " --" << o.name;
      const std::string below = o.kind == MethodOption::Kind::Choice ? "no-such-choice" : std::to_string(o.min - 1);
      try {
        set_method_option(m, o.name, below, parsed);
        ADD_FAILURE() << m.name << " --" << o.name << " took " << below;
      } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("--" + o.name), std::string::npos) << e.what();
      }
    }
}

TEST(Registry, AnOptionTheMethodDoesNotReadIsAnErrorNamingBoth) {
  FlattenOptions o;
  try {
    set_method_option(find_method("geodesic"), "relaxation", "energy", o);
    FAIL() << "geodesic took --relaxation";
  } catch (const InvalidInput& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("--relaxation"), std::string::npos) << w;
    EXPECT_NE(w.find("geodesic"), std::string::npos) << w;
    EXPECT_NE(w.find("--threshold-left"), std::string::npos) << w;  // lists what it does take
  }
  EXPECT_THROW(set_method_option(find_method("lscm"), "max-iterations", "3", o), InvalidInput);
  set_method_option(find_method("arap"), "max-iterations", "3", o);
  EXPECT_EQ(o.arap.max_iterations, 3);
  EXPECT_EQ(o.relax.max_iterations, RelaxOptions{}.max_iterations);  // same name, the other method's field
  set_method_option(find_method("relax"), "divergence-factor", "inf", o);
  EXPECT_TRUE(std::isinf(o.relax.divergence_factor));
  EXPECT_THROW(set_method_option(find_method("relax"), "omega", "nan", o), InvalidInput);
  EXPECT_THROW(set_method_option(find_method("relax"), "energy-tolerance", "inf", o), InvalidInput);
}

TEST(Registry, MethodOptionsReachTheMethod) {
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), 17, 17);
  FlattenOptions o;
  o.arap.max_iterations = 0;
  const Flattening start = flatten_grid(g, "arap", o);
  EXPECT_EQ(start.iterations, 0);
  EXPECT_EQ(assembled_mesh(start).UV,
            assembled_mesh(flatten_grid(g, "lscm")).UV);  // no iteration: the lscm start, laid out alike
  o.arap.max_iterations = 2;
  o.arap.energy_tolerance = 0;
  EXPECT_EQ(flatten_grid(g, "arap", o).iterations, 2);
  FlattenOptions r;
  r.relax.relaxation = RelaxOptions::Relaxation::Energy;
  r.relax.max_iterations = 1;
  r.relax.energy_tolerance = 0;
  for (const Chart& c : flatten_grid(g, "relax", r).charts) EXPECT_LE(c.figures.iterations, 1);
}

TEST(Registry, ChartIdsDependOnlyOnTheOptionsTheMethodReads) {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 17, 9);
  FlattenOptions a, b;
  b.relax.max_iterations = 7;  // read by relax, not by geodesic
  const Flattening ga = flatten_grid(g, "geodesic", a), gb = flatten_grid(g, "geodesic", b);
  ASSERT_EQ(ga.charts.size(), gb.charts.size());
  for (size_t k = 0; k < ga.charts.size(); ++k) EXPECT_EQ(ga.charts[k].id, gb.charts[k].id);
  const Flattening ra = flatten_grid(g, "relax", a), rb = flatten_grid(g, "relax", b);
  ASSERT_FALSE(ra.charts.empty());
  EXPECT_NE(ra.charts[0].id, rb.charts[0].id);
  EXPECT_NE(ra.charts[0].id, ga.charts[0].id);  // the method is part of the identity
}

// DESIGN.md convention 13: no string tests on method names outside the registry.
TEST(Registry, NoCodeOutsideTheRegistryTestsAMethodName) {
  // A comparison `method... == "name"` (or !=): the operator, a quoted method name, and the word
  // "method" in the 40 characters before it. (No std::regex: GCC 12 warns inside it under ASan.)
  auto tests_a_name = [](const std::string& text) {
    for (const char* name : {"catmull", "revolution", "geodesic", "relax", "lscm", "arap"})
      for (const char* op : {"==", "!="})
        for (const char* gap : {" ", ""}) {
          const std::string needle = std::string(op) + gap + "\"" + name + "\"";
          for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) {
            const size_t from = at > 40 ? at - 40 : 0;
            if (text.substr(from, at - from).find("method") != std::string::npos) return true;
          }
        }
    return false;
  };
  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(UNFURL_SOURCE_DIR) + "/src")) {
    const std::string p = e.path().string();
    if (!e.is_regular_file() || (e.path().extension() != ".cpp" && e.path().extension() != ".h")) continue;
    if (p.find("core/flatten/registry.") != std::string::npos) continue;
    std::ifstream in(p);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ++files;
    EXPECT_FALSE(tests_a_name(text)) << p;
  }
  EXPECT_GT(files, 100);
}

}  // namespace
}  // namespace unfurl
