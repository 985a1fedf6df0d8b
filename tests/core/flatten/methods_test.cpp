#include "core/flatten/methods.h"

#include <gtest/gtest.h>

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
  EXPECT_EQ(f.mesh.num_faces(), triangulate_grid(g).rows()) << "every triangle of the grid, once";
  EXPECT_TRUE(f.mesh.UV.allFinite());
  EXPECT_GE(f.num_pieces, 1);
  EXPECT_EQ(f.piece.size(), f.mesh.num_faces());
  EXPECT_EQ(f.piece.maxCoeff() + 1, f.num_pieces);
  const DistortionSummary s = summarize_distortion(f.mesh, {.normalise_area = !f.uv_scale_is_physical});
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
  EXPECT_THROW(flatten_mesh(m, "geodesic"), InvalidInput);  // a grid method
  EXPECT_THROW(flatten_mesh(m, "catmull"), InvalidInput);   // no texture coordinates
}

TEST(LastRegions, ThreePiecesSoleInteriorExterior) {
  const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), 41, 25);
  for (const char* method : {"geodesic", "relax"}) {
    const Flattening f = flatten_last_regions(g, method);
    EXPECT_EQ(f.num_pieces, 3);
    EXPECT_EQ(f.mesh.num_faces(), triangulate_grid(g).rows());
    EXPECT_EQ(summarize_distortion(f.mesh).flipped, 0) << method;
  }
  EXPECT_THROW(last_region_rects(sample_grid(*make_builtin_surface("cone"), 9, 9)), InvalidInput);
}

}  // namespace
}  // namespace unfurl
