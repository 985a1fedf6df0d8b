#include "core/curves/isoline_curves.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/curves/curve_meshes.h"
#include "core/curves/surface_distance.h"
#include "core/error.h"
#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {
namespace {

double longest_edge(const TriMesh& m) {
  double l = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) l = std::max(l, (m.V.row(m.F(f, k)) - m.V.row(m.F(f, (k + 1) % 3))).norm());
  return l;
}

TEST(IsolineCurves, OfHeightOnASphereAreCirclesAtTheirHeights) {
  const double R = 10;
  const TriMesh m = test::icosphere(4, R);
  const Eigen::VectorXd z = m.V.col(2);
  const std::vector<double> levels = {-6.5, 0.3, 4.0, 8.0};
  const SurfaceCurveSet set = isoline_curves(m, z, levels, "z");
  EXPECT_NO_THROW(check_surface_curves(m, set, "isolines"));
  ASSERT_EQ(set.curves.size(), levels.size());  // one closed loop per level
  // An edge point lies on a chord of the sphere: at most L^2 / (8 R) inside it (L the longest edge).
  const double sag = std::pow(longest_edge(m), 2) / (8 * R);
  for (size_t k = 0; k < levels.size(); ++k) {
    const SurfaceCurve& c = set.curves[k];
    EXPECT_TRUE(c.closed);
    char name[32];
    std::snprintf(name, sizeof name, "z=%.6g", levels[k]);
    EXPECT_EQ(c.name, name);
    const MatrixX3d X = positions(m, c);
    const double r_exact = std::sqrt(R * R - levels[k] * levels[k]), r_min = std::sqrt(std::pow(R - sag, 2) - levels[k] * levels[k]);
    double worst = 0;
    for (int i = 0; i < X.rows(); ++i) {
      EXPECT_NEAR(X(i, 2), levels[k], 1e-12);  // z is linear along every edge: exact
      const double r = std::hypot(X(i, 0), X(i, 1));
      EXPECT_LE(r, r_exact + 1e-9);
      EXPECT_GE(r, r_min - 1e-9);
      worst = std::max(worst, r_exact - r);
    }
    std::printf("z = %.2f: %lld points, radius error up to %.4f mm (bound %.4f)\n", levels[k], static_cast<long long>(X.rows()), worst,
                r_exact - r_min);
  }
}

TEST(IsolineCurves, OfTheDistanceFromAVertexOnAPlaneAreCircles) {
  const TriMesh m = test::jittered_plane(40, 40.0, 0.2, 4);
  const MeshGraph g = mesh_graph(m);
  int s = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
    if ((m.V.row(v) - Eigen::RowVector3d(20, 20, 0)).norm() < (m.V.row(s) - Eigen::RowVector3d(20, 20, 0)).norm()) s = v;
  const Eigen::Vector3d c0 = m.V.row(s);
  double worst_of[2] = {0, 0};
  for (DistanceMethod method : {DistanceMethod::heat, DistanceMethod::edges}) {
    const Eigen::VectorXd d = surface_distance(g, {SurfacePoint::at_vertex(s)}, method);
    const SurfaceCurveSet set = isoline_curves(m, d, {5.0, 10.0}, "distance");
    EXPECT_NO_THROW(check_surface_curves(m, set, "isolines"));
    ASSERT_EQ(set.curves.size(), 2u);
    double worst = 0;
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_TRUE(set.curves[k].closed);
      const double level = k == 0 ? 5.0 : 10.0;
      const MatrixX3d X = positions(m, set.curves[k]);
      for (int i = 0; i < X.rows(); ++i) worst = std::max(worst, std::abs((X.row(i).transpose() - c0).norm() - level) / level);
    }
    std::printf("%s: the circles' radii off by up to %.4f of the level\n", distance_method_name(method), worst);
    worst_of[method == DistanceMethod::heat ? 0 : 1] = worst;
  }
  // Measured: heat 0.079, edges 0.189 (edge paths overestimate across triangles).
  EXPECT_LT(worst_of[0], 0.09);
  EXPECT_LT(worst_of[0], worst_of[1] / 2);
}

TEST(IsolineCurves, OpenWhereTheLevelSetMeetsTheBoundaryAndRefusesBadInput) {
  const TriMesh m = test::jittered_plane(10, 10.0, 0.0, 1);
  const Eigen::VectorXd x = m.V.col(0);
  const SurfaceCurveSet set = isoline_curves(m, x, {2.5}, "x");
  ASSERT_EQ(set.curves.size(), 1u);
  EXPECT_FALSE(set.curves[0].closed);
  const MatrixX3d X = positions(m, set.curves[0]);
  EXPECT_NEAR(X.col(1).minCoeff(), 0, 1e-12);
  EXPECT_NEAR(X.col(1).maxCoeff(), 10, 1e-12);
  EXPECT_THROW(isoline_curves(m, Eigen::VectorXd::Zero(3), {0.0}), InvalidInput);
  EXPECT_THROW(isoline_curves(m, x, {NAN}), InvalidInput);
  EXPECT_EQ(isoline_levels(0, 10, 4), (std::vector<double>{1.25, 3.75, 6.25, 8.75}));
}

}  // namespace
}  // namespace unfurl
