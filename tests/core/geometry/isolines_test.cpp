#include "core/geometry/isolines.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/geometry/mesh_curvature.h"
#include "core/geometry/sampled_mesh.h"
#include "core/surface/builtin_surfaces.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

TEST(Isolines, LinearFieldOnAPlaneGivesOneStraightOpenLine) {
  const TriMesh m = test::grid_disc(6);
  const IsolineResult r = isolines(m, m.V.col(0), 0.37);
  ASSERT_GT(r.points.rows(), 0);
  for (int p = 0; p < r.points.rows(); ++p) EXPECT_NEAR(r.points(p, 0), 0.37, 1e-14);
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_FALSE(r.polylines[0].closed);
  EXPECT_EQ(r.polylines[0].points.size(), static_cast<size_t>(r.points.rows()));
  EXPECT_EQ(r.segments.rows(), r.points.rows() - 1);
  // The line crosses the square from y = 0 to y = 1.
  const int a = r.polylines[0].points.front(), b = r.polylines[0].points.back();
  EXPECT_NEAR(std::abs(r.points(a, 1) - r.points(b, 1)), 1, 1e-14);
}

TEST(Isolines, LatitudeOfSphereIsOneClosedLoopAtTheLevel) {
  // z is linear in space, so the crossings on the chords lie exactly at z = 20.
  const test::SampledMesh s = test::sample_mesh(make_builtin_surface("sphere"), 33, 17);
  const IsolineResult r = isolines(s.mesh, s.mesh.V.col(2), 20);
  ASSERT_EQ(r.polylines.size(), 1u);
  EXPECT_TRUE(r.polylines[0].closed);
  EXPECT_EQ(r.segments.rows(), r.points.rows());
  for (int p = 0; p < r.points.rows(); ++p) EXPECT_NEAR(r.points(p, 2), 20, 1e-12);
}

// Parabolic lines K = 0 of the torus from the angle-defect K: the top and bottom circles
// z = +-rho, r = R (cos v = 0). Returns the largest distance of a crossing from them.
double parabolic_line_error(int res) {
  // nv - 1 = 12 res + 1 steps in v: not a multiple of 4, so no grid circle lies on v = +-pi/2 and K
  // changes sign strictly inside edges (h roughly halves from one resolution to the next).
  const test::SampledMesh s = test::sample_mesh(make_builtin_surface("torus"), 24 * res + 1, 12 * res + 2);
  const MeshCurvatureResult c = mesh_curvature(s.mesh);
  const IsolineResult r = isolines(s.mesh, c.K);
  EXPECT_EQ(r.polylines.size(), 2u);
  double e = 0;
  for (const Polyline& l : r.polylines) {
    EXPECT_TRUE(l.closed);
    EXPECT_EQ(l.points.size(), static_cast<size_t>(2 * 24 * res));  // one crossing per edge of a band
  }
  for (int p = 0; p < r.points.rows(); ++p) {
    const Eigen::RowVector3d x = r.points.row(p);
    const double radial = std::hypot(x[0], x[1]);
    e = std::max(e, std::hypot(radial - 60, std::abs(x[2]) - 20));
  }
  return e;
}

TEST(Isolines, ParabolicLinesOfTorusConverge) {
  const double e1 = parabolic_line_error(1), e2 = parabolic_line_error(2), e4 = parabolic_line_error(4);
  EXPECT_GT(e1 / e2, 3);
  EXPECT_GT(e2 / e4, 3);
  EXPECT_LT(e4, 0.05);  // mm, on a tube of radius 20
}

TEST(Isolines, RejectsBadInput) {
  const TriMesh m = test::tetrahedron();
  EXPECT_THROW(isolines(m, Eigen::VectorXd::Zero(5)), InvalidInput);
  EXPECT_THROW(isolines(m, Eigen::VectorXd::Zero(4), std::nan("")), InvalidInput);
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(4);
  phi[0] = INFINITY;
  EXPECT_THROW(isolines(m, phi), InvalidInput);
}

}  // namespace
}  // namespace unfurl
