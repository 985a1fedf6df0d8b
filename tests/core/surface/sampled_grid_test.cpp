#include "core/surface/sampled_grid.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <utility>

#include "core/error.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/cone.h"
#include "core/surface/sphere.h"

namespace unfurl {
namespace {

TEST(SampledGrid, HoldsNuTimesNvPointsAlongIsoparametrics) {
  const SurfacePtr s = make_builtin_surface("cylinder");
  const SampledGrid g = sample_grid(*s, 7, 5);
  EXPECT_EQ(g.M.rows(), 35);
  EXPECT_EQ(g.N.rows(), 35);
  EXPECT_EQ(g.u.size(), 7);
  EXPECT_EQ(g.v.size(), 5);
  EXPECT_DOUBLE_EQ(g.u[0], g.domain.u0);
  EXPECT_DOUBLE_EQ(g.u[6], g.domain.u1);
  // Row-major: M_ij = x(u_i, v_j).
  EXPECT_LT((g.point(3, 2) - s->position(g.u[3], g.v[2])).norm(), 1e-12);
}

TEST(SampledGrid, TriangulationSplitsEachQuadAsSection21) {
  const SampledGrid g = sample_grid(*make_builtin_surface("landscape"), 4, 3);
  const MatrixX3i F = triangulate_grid(g);
  ASSERT_EQ(F.rows(), grid_triangle_count(4, 3));
  // First quad (i=1, j=1): {M00, M10, M01} and {M01, M10, M11}.
  EXPECT_EQ(F.row(0), Eigen::RowVector3i(g.index(0, 0), g.index(1, 0), g.index(0, 1)));
  EXPECT_EQ(F.row(1), Eigen::RowVector3i(g.index(0, 1), g.index(1, 0), g.index(1, 1)));
}

class EveryBuiltinGrid : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryBuiltinGrid, TrianglesFaceAlongTheSurfaceNormal) {
  const SampledGrid g = sample_grid(*make_builtin_surface(GetParam()), 24, 17);
  const MatrixX3i F = triangulate_grid(g);
  EXPECT_GT(F.rows(), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = g.M.row(F(f, 0)), b = g.M.row(F(f, 1)), c = g.M.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    ASSERT_GT(n.norm(), 0) << "degenerate triangle " << f;
    const Eigen::Vector3d avg = g.N.row(F(f, 0)) + g.N.row(F(f, 1)) + g.N.row(F(f, 2));
    EXPECT_GT(n.dot(avg), 0) << GetParam() << " triangle " << f;
  }
  EXPECT_TRUE(g.M.allFinite());
  EXPECT_TRUE(g.N.allFinite());
}

INSTANTIATE_TEST_SUITE_P(Surfaces, EveryBuiltinGrid, ::testing::ValuesIn(builtin_surface_names()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// Counts undirected edges and how many faces use each.
std::pair<int, bool> edges_and_closed(const TriMesh& m) {
  std::map<std::pair<int, int>, int> count;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      int a = m.F(f, c), b = m.F(f, (c + 1) % 3);
      if (a > b) std::swap(a, b);
      ++count[{a, b}];
    }
  bool closed = true;
  for (const auto& [e, n] : count) closed = closed && n == 2;
  return {static_cast<int>(count.size()), closed};
}

TEST(GridToMesh, SphereWeldsSeamAndPolesIntoAClosedGenusZeroSurface) {
  const SampledGrid g = sample_grid(*make_sphere({10, 90}), 17, 9);
  const TriMesh m = grid_to_mesh(g);
  // 16 distinct longitudes x 7 interior latitudes + 2 poles.
  EXPECT_EQ(m.num_vertices(), 16 * 7 + 2);
  const auto [E, closed] = edges_and_closed(m);
  EXPECT_TRUE(closed);
  EXPECT_EQ(m.num_vertices() - E + m.num_faces(), 2);
}

TEST(GridToMesh, KeepsOneUvPerGridPointSoThePeriodicSeamIsSplit) {
  const SampledGrid g = sample_grid(*make_builtin_surface("cylinder"), 9, 4);
  MatrixX2d UV(g.M.rows(), 2);
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) UV.row(g.index(i, j)) << i, j;
  const TriMesh m = grid_to_mesh(g, UV);
  EXPECT_EQ(m.num_vertices(), 8 * 4);
  EXPECT_EQ(m.UV.rows(), 36);
  EXPECT_TRUE(m.has_uv());
  const auto [E, closed] = edges_and_closed(m);
  EXPECT_FALSE(closed);                                     // open at top and bottom
  EXPECT_EQ(m.num_vertices() - E + m.num_faces(), 0);      // an annulus
  EXPECT_THROW(grid_to_mesh(g, MatrixX2d(3, 2)), InvalidInput);
}

TEST(SampledGrid, ConeSamplesNeverTouchTheApex) {
  const ConeParams p{100, 30, 0.05, 360};
  const SampledGrid g = sample_grid(*make_cone(p), 33, 33);
  const Eigen::RowVector3d apex(0, 0, p.height);
  const double min_dist = (g.M.rowwise() - apex).rowwise().norm().minCoeff();
  EXPECT_NEAR(min_dist, 0.05 * cone_slant(p), 1e-9);
}

TEST(SampledGrid, RejectsGridsTooSmallOrTooLarge) {
  const SurfacePtr s = make_builtin_surface("cone");
  EXPECT_THROW(sample_grid(*s, 1, 10), InvalidInput);
  EXPECT_THROW(sample_grid(*s, 10, 0), InvalidInput);
  EXPECT_THROW(sample_grid(*s, 30000, 10), InvalidInput);
}

}  // namespace
}  // namespace unfurl
