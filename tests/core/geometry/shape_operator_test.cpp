#include "core/geometry/shape_operator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/geometry/sampled_mesh.h"
#include "core/geometry/vertex_normals.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/fundamental_forms.h"
#include "core/surface/surface_normal.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

constexpr double kRho = 20;  // torus defaults: R = 60, rho = 20

TEST(ShapeOperator, ExactOnAnyTriangulationOfASphere) {
  // Max's normals are exact for points on a sphere, so dn = e / R along every edge and eq. 10 gives
  // S = -I / R (outward normals) on every triangle, whatever its shape.
  test::SampledMesh s = test::sample_mesh(make_builtin_surface("sphere"), 33, 17);
  test::jitter_parameters(s, 0.3, 3);
  const ShapeOperatorResult r = shape_operator(s.mesh);
  for (int i = 0; i < s.mesh.num_vertices(); ++i) {
    EXPECT_NEAR(r.k1[i], -1 / 50.0, 1e-10);
    EXPECT_NEAR(r.k2[i], -1 / 50.0, 1e-10);
    EXPECT_NEAR(r.d1.row(i).dot(r.normal.row(i)), 0, 1e-12);
    EXPECT_NEAR(r.d2.row(i).norm(), 1, 1e-12);
  }
}

TEST(ShapeOperator, PrincipalDirectionsFollowTorusMeridiansAndParallels) {
  const test::SampledMesh s = test::sample_mesh(make_builtin_surface("torus"), 49, 25);
  const ShapeOperatorResult r = shape_operator(s.mesh);
  double worst = 0;
  for (int i = 0; i < s.mesh.num_vertices(); ++i) {
    const SurfaceDerivatives d = s.surface->derivatives(s.param(i, 0), s.param(i, 1));
    // The meridian (x_v) carries the tube curvature 1/rho, the larger in magnitude.
    const Eigen::RowVector3d dir = std::abs(r.k1[i]) > std::abs(r.k2[i]) ? r.d1.row(i) : r.d2.row(i);
    worst = std::max(worst, 1 - std::abs(dir.dot(d.xv.normalized().transpose())));
    EXPECT_NEAR(std::max(std::abs(r.k1[i]), std::abs(r.k2[i])), 1 / kRho, 0.01 / kRho);  // 1 % on this 48 x 24 grid
  }
  EXPECT_LT(worst, 1e-5);  // 1 - cos of the angle: within 0.3 degrees
}

TEST(ShapeOperator, UsesGivenNormals) {
  const test::SampledMesh s = test::sample_mesh(make_builtin_surface("torus"), 25, 13);
  ShapeOperatorOptions o;
  o.normals.resize(s.mesh.num_vertices(), 3);
  for (int i = 0; i < s.mesh.num_vertices(); ++i)
    o.normals.row(i) = 3 * unit_normal(*s.surface, s.param(i, 0), s.param(i, 1)).transpose();
  const ShapeOperatorResult r = shape_operator(s.mesh, o);
  EXPECT_LT((r.normal - o.normals / 3).cwiseAbs().maxCoeff(), 1e-14);
  const test::ExactCurvature ex = test::exact_curvature(s);
  std::vector<int> all(static_cast<size_t>(s.mesh.num_vertices()));
  for (int i = 0; i < s.mesh.num_vertices(); ++i) all[static_cast<size_t>(i)] = i;
  EXPECT_LT(test::max_error(r.k1, ex.k1, all), 0.05 / kRho);  // 5 % on this coarse 24 x 12 grid
}

// Errors of the eq. 12 tensor on the torus: C(par, par, mer) against d k_par / ds along the
// meridian, and C(mer, mer, mer), C(par, par, par), which vanish by symmetry.
struct DerivativeErrors {
  double cross, pure;
};
DerivativeErrors torus_derivative_errors(int r) {
  const test::SampledMesh s = test::sample_mesh(make_builtin_surface("torus"), 24 * r + 1, 12 * r + 1);
  ShapeOperatorOptions o;
  o.derivative = true;
  const ShapeOperatorResult res = shape_operator(s.mesh, o);
  EXPECT_EQ(res.dcurv.rows(), s.mesh.num_vertices());
  auto k_par = [&](double u, double v) {
    const Eigen::Vector2d k = principal_curvatures(fundamental_forms(*s.surface, u, v));
    return std::abs(k[0]) < std::abs(k[1]) ? k[0] : k[1];
  };
  DerivativeErrors e{0, 0};
  for (int i = 0; i < s.mesh.num_vertices(); ++i) {
    const double u = s.param(i, 0), v = s.param(i, 1), hv = 1e-5;
    const double exact = (k_par(u, v + hv) - k_par(u, v - hv)) / (2 * hv) / kRho;  // |x_v| = rho
    const Eigen::Vector3d xv = s.surface->derivatives(u, v).xv.normalized();
    const bool mer_is_1 = std::abs(res.k1[i]) > std::abs(res.k2[i]);
    const Eigen::RowVector4d c = res.dcurv.row(i);
    // In (d1, d2): a = C(1,1,1), b = C(1,1,2), c = C(1,2,2), d = C(2,2,2).
    const double sign = (mer_is_1 ? res.d1.row(i) : res.d2.row(i)).dot(xv.transpose()) > 0 ? 1 : -1;
    const double cross = mer_is_1 ? c[2] : c[1];
    e.cross = std::max(e.cross, std::abs(sign * cross - exact));
    e.pure = std::max({e.pure, std::abs(c[0]), std::abs(c[3])});
  }
  return e;
}

TEST(ShapeOperator, DerivativeTensorConvergesOnTorus) {
  const DerivativeErrors e1 = torus_derivative_errors(1), e2 = torus_derivative_errors(2),
                         e4 = torus_derivative_errors(4);
  // k_par = cos v / (R + rho cos v): |d k_par / ds| = R |sin v| / (R + rho cos v)^2 / rho, 1/1200 mm^-2
  // at v = pi/2. Measured errors fall by 3.6 (cross) and 3 (pure) per halving; 1 % of scale at 96 x 48.
  const double scale = 1 / (60.0 * kRho);
  EXPECT_GT(e1.cross / e2.cross, 3);
  EXPECT_GT(e2.cross / e4.cross, 3);
  EXPECT_GT(e1.pure / e2.pure, 2.5);
  EXPECT_GT(e2.pure / e4.pure, 2.5);
  EXPECT_LT(e4.cross, 0.02 * scale);
  EXPECT_LT(e4.pure, 0.02 * scale);
}

TEST(ShapeOperator, DerivativeTensorVanishesOnSphere) {
  const test::SampledMesh s = test::sample_mesh(make_builtin_surface("sphere"), 33, 17);
  ShapeOperatorOptions o;
  o.derivative = true;
  EXPECT_LT(shape_operator(s.mesh, o).dcurv.cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(shape_operator(s.mesh).dcurv.rows(), 0);
}

TEST(ShapeOperator, RejectsBadInput) {
  const TriMesh m = test::tetrahedron();
  ShapeOperatorOptions o;
  o.normals = MatrixX3d::Ones(3, 3);
  EXPECT_THROW(shape_operator(m, o), InvalidInput);
  o.normals = vertex_normals(m);
  o.normals(2, 1) = std::nan("");
  EXPECT_THROW(shape_operator(m, o), InvalidInput);
  o.normals.row(2).setZero();
  EXPECT_THROW(shape_operator(m, o), InvalidInput);
  TriMesh bad = m;
  bad.F(3, 0) = 4;
  EXPECT_THROW(shape_operator(bad), InvalidInput);
}

}  // namespace
}  // namespace unfurl
