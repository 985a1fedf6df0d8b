#include "core/mesh/sphere_mesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/mesh/topology.h"
#include "core/mesh/validate.h"

namespace unfurl {
namespace {

// The volume enclosed by a closed mesh, by the divergence theorem: positive when its faces turn
// counter-clockwise seen from outside.
double signed_volume(const TriMesh& m) {
  double v = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    v += a.dot(b.cross(c)) / 6;
  }
  return v;
}

// A closed, consistently oriented, manifold sphere (genus 0) without degenerate faces.
void expect_closed_sphere(const TriMesh& m) {
  const ValidationReport r = validate(m);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.orientable);
  EXPECT_TRUE(r.orientation_conflicts.empty());
  EXPECT_TRUE(r.non_manifold_edges.empty());
  EXPECT_TRUE(r.degenerate_faces.empty());
  EXPECT_EQ(r.num_components, 1);
  EXPECT_EQ(euler_characteristic(m), 2);
}

TEST(SphereMesh, TheIcosahedronHasThirtyEqualEdgesOfItsCircumradiusLength) {
  const double R = 3;
  const TriMesh m = icosphere_mesh(0, R);
  ASSERT_EQ(m.num_vertices(), 12);
  ASSERT_EQ(m.num_faces(), 20);
  // Edge of the regular icosahedron of circumradius R: a = 4 R / sqrt(10 + 2 sqrt 5).
  const double a = 4 * R / std::sqrt(10 + 2 * std::sqrt(5.0));
  const EdgeTopology topo = edge_topology(m);
  ASSERT_EQ(topo.num_edges(), 30);
  for (int e = 0; e < topo.num_edges(); ++e)
    EXPECT_NEAR((m.V.row(topo.E(e, 0)) - m.V.row(topo.E(e, 1))).norm(), a, 1e-14 * R) << "edge " << e;
  expect_closed_sphere(m);
  // Its volume, (5/12)(3 + sqrt 5) a^3, and outward.
  EXPECT_NEAR(signed_volume(m), 5.0 / 12 * (3 + std::sqrt(5.0)) * a * a * a, 1e-12 * R * R * R);
}

TEST(SphereMesh, EachIcosphereLevelQuadruplesTheFacesOnTheSphereAndApproachesItsVolume) {
  const double R = 10, ball = 4.0 / 3 * std::numbers::pi * R * R * R;
  double previous = 0;
  for (int levels = 1; levels <= 4; ++levels) {
    const TriMesh m = icosphere_mesh(levels, R);
    const int p = 1 << (2 * levels);  // 4^levels
    EXPECT_EQ(m.num_faces(), 20 * p);
    EXPECT_EQ(m.num_vertices(), 10 * p + 2);
    for (int v = 0; v < m.num_vertices(); ++v) EXPECT_NEAR(m.V.row(v).norm(), R, 1e-13 * R) << v;
    expect_closed_sphere(m);
    // Inscribed: below the ball's volume, and closer with each level.
    const double vol = signed_volume(m);
    EXPECT_LT(vol, ball);
    EXPECT_GT(vol, previous);
    previous = vol;
  }
  EXPECT_GT(previous, 0.995 * ball);
}

TEST(SphereMesh, TheUvSphereHasItsRingsAtEqualPolarAnglesAndFansAtThePoles) {
  const int rings = 6, sectors = 8;
  const double R = 2;
  const TriMesh m = uv_sphere_mesh(rings, sectors, R);
  ASSERT_EQ(m.num_vertices(), 2 + (rings - 1) * sectors);
  ASSERT_EQ(m.num_faces(), 2 * sectors * (rings - 1));
  EXPECT_EQ(m.V.row(0), Eigen::RowVector3d(0, 0, R));
  EXPECT_EQ(m.V.row(m.num_vertices() - 1), Eigen::RowVector3d(0, 0, -R));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const Eigen::RowVector3d x = m.V.row(1 + (i - 1) * sectors + j);
      EXPECT_NEAR(x.norm(), R, 1e-15 * R);
      EXPECT_NEAR(std::acos(x.z() / R), std::numbers::pi * i / rings, 1e-14);
      EXPECT_NEAR(std::remainder(std::atan2(x.y(), x.x()) - 2 * std::numbers::pi * j / sectors, 2 * std::numbers::pi),
                  0, 1e-14);
    }
  int at_poles = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) at_poles += m.F(f, k) == 0 || m.F(f, k) == m.num_vertices() - 1;
  EXPECT_EQ(at_poles, 2 * sectors);
  expect_closed_sphere(m);
  EXPECT_GT(signed_volume(m), 0);
  EXPECT_LT(signed_volume(m), 4.0 / 3 * std::numbers::pi * R * R * R);
}

}  // namespace
}  // namespace unfurl
