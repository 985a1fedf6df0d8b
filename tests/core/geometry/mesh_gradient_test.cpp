#include "core/geometry/mesh_gradient.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "core/geometry/sampled_mesh.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/surface_normal.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

TEST(MeshGradient, LinearFieldOnIrregularPlaneIsExactPerFaceAndVertex) {
  TriMesh m = test::grid_disc(5);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-0.05, 0.05);
  for (int i = 0; i < m.num_vertices(); ++i) m.V.row(i) += Eigen::RowVector3d(U(rng), U(rng), 0);
  const Eigen::VectorXd phi = 2 * m.V.col(0) - 3 * m.V.col(1) + Eigen::VectorXd::Constant(m.num_vertices(), 7);
  const Eigen::RowVector3d g(2, -3, 0);
  const MatrixX3d G = face_gradients(m, phi), Gv = vertex_gradients(m, phi);
  for (int f = 0; f < m.num_faces(); ++f) EXPECT_LT((G.row(f) - g).norm(), 1e-12);
  for (int i = 0; i < m.num_vertices(); ++i) EXPECT_LT((Gv.row(i) - g).norm(), 1e-12);
}

TEST(MeshGradient, FaceGradientOfASpatialLinearFunctionIsItsProjectionOnTheFace) {
  // Eq. 15: the gradient lies in the triangle's plane; for phi = a . x it is a minus its normal part.
  test::SampledMesh s = test::sample_mesh(make_builtin_surface("torus"), 13, 9);
  const Eigen::Vector3d a(0.3, -1.2, 2.0);
  const Eigen::VectorXd phi = s.mesh.V * a;
  const MatrixX3d G = face_gradients(s.mesh, phi);
  for (int f = 0; f < s.mesh.num_faces(); ++f) {
    const Eigen::Vector3d p0 = s.mesh.V.row(s.mesh.F(f, 0)), p1 = s.mesh.V.row(s.mesh.F(f, 1)),
                          p2 = s.mesh.V.row(s.mesh.F(f, 2));
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0).normalized();
    EXPECT_LT((G.row(f).transpose() - (a - a.dot(n) * n)).norm(), 1e-12);
  }
}

// Max error of the vertex gradient of phi = z on the sphere against the exact surface gradient
// e_z - (e_z . n) n, away from the poles.
double sphere_gradient_error(int r) {
  const test::SampledMesh s = test::sample_mesh(make_builtin_surface("sphere"), 20 * r + 1, 10 * r + 1);
  const MatrixX3d G = vertex_gradients(s.mesh, s.mesh.V.col(2));
  double e = 0;
  for (int i : test::select_vertices(s, [](double, double v) { return std::abs(v) < std::numbers::pi / 3; })) {
    const Eigen::Vector3d n = unit_normal(*s.surface, s.param(i, 0), s.param(i, 1));
    const Eigen::Vector3d exact = Eigen::Vector3d::UnitZ() - n.z() * n;
    e = std::max(e, (G.row(i).transpose() - exact).norm());
  }
  return e;
}

TEST(MeshGradient, VertexGradientConvergesOnSphere) {
  const double e1 = sphere_gradient_error(1), e2 = sphere_gradient_error(2), e4 = sphere_gradient_error(4);
  EXPECT_GT(e1 / e2, 3);  // second order: the Voronoi-weighted average cancels the O(h) face errors
  EXPECT_GT(e2 / e4, 3);
  EXPECT_LT(e4, 2e-3);  // |exact| <= 1
}

TEST(MeshGradient, RejectsBadFields) {
  const TriMesh m = test::tetrahedron();
  EXPECT_THROW(face_gradients(m, Eigen::VectorXd::Zero(3)), InvalidInput);
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(4);
  phi[2] = std::nan("");
  EXPECT_THROW(vertex_gradients(m, phi), InvalidInput);
  TriMesh bad = m;
  bad.F(0, 2) = 17;
  EXPECT_THROW(face_gradients(bad, Eigen::VectorXd::Zero(4)), InvalidInput);
}

}  // namespace
}  // namespace unfurl
