#include "core/curves/ray_pick.h"

#include <gtest/gtest.h>

#include <random>

#include "core/curves/curve_meshes.h"
#include "core/error.h"

namespace unfurl {
namespace {

TEST(RayPick, HitsTheSphereWhereTheRayFirstMeetsTheExactSphereWithinTheChordError) {
  const double R = 10;
  const TriMesh m = test::icosphere(3, R);
  const TriangleGrid grid = triangle_grid(m);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 1);
  // The mesh lies between radius R cos(largest half-angle of an edge) and R: a hit is within that band
  // and on the ray, and nearer than the ray's exit from the sphere.
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d o = 30 * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d target = 3 * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d d = target - o;
    const auto h = ray_pick(grid, o, d);
    ASSERT_TRUE(h.has_value());
    const double r = h->hit.position.norm();
    EXPECT_LE(r, R + 1e-9);
    EXPECT_GE(r, R * 0.99);
    EXPECT_NEAR((o + h->t * d - h->hit.position).norm(), 0, 1e-9);
    // First hit: the exact sphere's entry point is within 2% of R of it.
    const double b = o.dot(d) / d.squaredNorm(), c = (o.squaredNorm() - R * R) / d.squaredNorm();
    const double t_in = -b - std::sqrt(b * b - c);
    EXPECT_NEAR(h->t * d.norm(), t_in * d.norm(), 0.2);
  }
}

TEST(RayPick, ReturnsTheVertexEdgeOrFacePointUnderAVerticalRayAndNothingBeside) {
  const TriMesh m = test::jittered_plane(4, 4.0, 0.0, 1);
  const TriangleGrid grid = triangle_grid(m);
  const auto v = ray_pick(grid, {1, 1, 5}, {0, 0, -1});
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->hit.point.kind, SurfacePoint::Kind::Vertex);
  EXPECT_NEAR(v->t, 5, 1e-12);
  const auto f = ray_pick(grid, {2.25, 3.6, -2}, {0, 0, 1});  // from below: both sides count
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->hit.point.kind, SurfacePoint::Kind::Face);
  EXPECT_TRUE(f->hit.position.isApprox(Eigen::Vector3d(2.25, 3.6, 0)));
  EXPECT_FALSE(ray_pick(grid, {5, 5, 5}, {0, 0, -1}).has_value());
  EXPECT_FALSE(ray_pick(grid, {2, 2, 5}, {0, 0, 1}).has_value());  // pointing away
  EXPECT_THROW(ray_pick(grid, {0, 0, 1}, {0, 0, 0}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
