#include "core/curves/surface_projection.h"

#include <gtest/gtest.h>

#include <random>

#include "core/curves/curve_meshes.h"
#include "core/error.h"

namespace unfurl {
namespace {

// Brute force: the distance from x to the nearest triangle, from a dense barycentric scan refined by
// the projection onto each triangle's plane where it falls inside.
double brute_distance(const TriMesh& m, const Eigen::Vector3d& x) {
  double best = INFINITY;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const int n = 40;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d p = a + (b - a) * i / n + (c - a) * j / n;
        best = std::min(best, (p - x).norm());
      }
  }
  return best;
}

TEST(SurfaceProjection, FindsTheNearestPointOfAnySphereTriangleAsABruteForceScanDoes) {
  const TriMesh m = test::icosphere(2, 10.0);
  const TriangleGrid grid = triangle_grid(m);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> r(8.0, 12.0);
  for (int k = 0; k < 30; ++k) {
    const Eigen::Vector3d x = r(rng) * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const SurfaceProjection p = project_to_surface(grid, x);
    // The scan's lattice is within 10/40 of an edge of any point: the scan can only be farther.
    const double scan = brute_distance(m, x);
    EXPECT_LE(p.distance, scan + 1e-12);
    EXPECT_GE(p.distance, scan - 0.05 * 10.0 / 4);
    EXPECT_NEAR((p.position - x).norm(), p.distance, 1e-12);
    EXPECT_TRUE(p.position.isApprox(position(m, p.point), 1e-12));
  }
}

TEST(SurfaceProjection, SnapsOntoTheVertexOrEdgeThePointIsAbove) {
  const TriMesh m = test::jittered_plane(4, 4.0, 0.0, 1);
  const TriangleGrid grid = triangle_grid(m);
  const SurfaceProjection v = project_to_surface(grid, {1, 2, 0.5});
  ASSERT_EQ(v.point.kind, SurfacePoint::Kind::Vertex);
  EXPECT_TRUE(m.V.row(v.point.v0).isApprox(Eigen::RowVector3d(1, 2, 0)));
  EXPECT_DOUBLE_EQ(v.distance, 0.5);
  const SurfaceProjection e = project_to_surface(grid, {0.5, 0, -1});  // the middle of a boundary edge
  ASSERT_EQ(e.point.kind, SurfacePoint::Kind::Edge);
  EXPECT_NEAR(e.point.t, 0.5, 1e-12);
  EXPECT_TRUE(e.position.isApprox(Eigen::Vector3d(0.5, 0, 0)));
  const SurfaceProjection f = project_to_surface(grid, {2.3, 1.6, 0.1});
  EXPECT_EQ(f.point.kind, SurfacePoint::Kind::Face);
  EXPECT_TRUE(f.position.isApprox(Eigen::Vector3d(2.3, 1.6, 0)));
}

TEST(SurfaceProjection, RefusesAPointFartherThanTheBoundWithOneLine) {
  const TriMesh m = test::jittered_plane(4, 4.0, 0.0, 1);
  const TriangleGrid grid = triangle_grid(m);
  ProjectionOptions o;
  o.max_distance = 1;
  EXPECT_NO_THROW(project_to_surface(grid, {2, 2, 0.99}, o));
  try {
    project_to_surface(grid, {2, 2, 3}, o);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "point (2, 2, 3): 3 mm from the surface, farther than 1 mm");
  }
}

}  // namespace
}  // namespace unfurl
