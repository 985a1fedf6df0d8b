// The symmetric Dirichlet energy (symmetric_dirichlet.h): its density in singular values, its
// gradient against finite differences, its closed-form projected Hessian against a numerical
// eigenvalue clamp, and the mesh energy's gradient and Hessian against finite differences.
#include "core/flatten/energy/symmetric_dirichlet.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "support/small_meshes.h"

namespace unfurl {
namespace {

Eigen::Matrix2d random_jacobian(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (;;) {
    Eigen::Matrix2d J;
    J << u(rng), u(rng), u(rng), u(rng);
    if (J.determinant() > 0.05) return J;
  }
}

Eigen::Matrix2d unvec(const Eigen::Vector4d& f) {
  Eigen::Matrix2d J;
  J << f[0], f[2], f[1], f[3];
  return J;
}

TEST(SymmetricDirichlet, DensityIsSumOfSquaredSingularValuesAndInverses) {
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(0.7).toRotationMatrix(), Q = Eigen::Rotation2Dd(-1.9).toRotationMatrix();
  for (const auto& [s1, s2] : {std::pair{1.0, 1.0}, {2.0, 0.5}, {0.1, 3.0}}) {
    const Eigen::Matrix2d J = R * Eigen::Vector2d(s1, s2).asDiagonal() * Q;
    EXPECT_NEAR(symmetric_dirichlet_density(J), s1 * s1 + 1 / (s1 * s1) + s2 * s2 + 1 / (s2 * s2), 1e-12);
  }
  EXPECT_DOUBLE_EQ(symmetric_dirichlet_density(R), 4.0);  // a rotation: the minimum
  EXPECT_TRUE(std::isinf(symmetric_dirichlet_density(Eigen::Vector2d(1, -1).asDiagonal())));  // flipped
  EXPECT_TRUE(std::isinf(symmetric_dirichlet_density(Eigen::Matrix2d::Zero())));               // collapsed
}

TEST(SymmetricDirichlet, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix2d J = random_jacobian(rng);
    Eigen::Vector4d g;
    Eigen::Matrix4d h;
    symmetric_dirichlet_derivatives(J, g, h);
    const Eigen::Vector4d f(J(0, 0), J(1, 0), J(0, 1), J(1, 1));
    for (int i = 0; i < 4; ++i) {
      const double e = 1e-6;
      Eigen::Vector4d fp = f, fm = f;
      fp[i] += e;
      fm[i] -= e;
      const double fd = (symmetric_dirichlet_density(unvec(fp)) - symmetric_dirichlet_density(unvec(fm))) / (2 * e);
      EXPECT_NEAR(g[i], fd, 1e-5 * (1 + std::abs(fd))) << trial << " " << i;
    }
  }
}

TEST(SymmetricDirichlet, ProjectedHessianIsTheExactOneWithNegativeEigenvaluesClamped) {
  std::mt19937 rng(5);
  int clamped = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix2d J = random_jacobian(rng);
    Eigen::Vector4d g;
    Eigen::Matrix4d h;
    symmetric_dirichlet_derivatives(J, g, h);
    // The exact Hessian by central differences of the gradient, clamped numerically.
    const Eigen::Vector4d f(J(0, 0), J(1, 0), J(0, 1), J(1, 1));
    Eigen::Matrix4d exact;
    for (int i = 0; i < 4; ++i) {
      const double e = 1e-6;
      Eigen::Vector4d fp = f, fm = f, gp, gm;
      Eigen::Matrix4d unused;
      fp[i] += e;
      fm[i] -= e;
      symmetric_dirichlet_derivatives(unvec(fp), gp, unused);
      symmetric_dirichlet_derivatives(unvec(fm), gm, unused);
      exact.col(i) = (gp - gm) / (2 * e);
    }
    exact = 0.5 * (exact + exact.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(exact);
    clamped += eig.eigenvalues().minCoeff() < 0;
    const Eigen::Matrix4d projected =
        eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
    EXPECT_LT((h - projected).norm(), 1e-4 * (1 + projected.norm())) << trial;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(h).eigenvalues().minCoeff(), -1e-9 * h.norm()) << trial;
  }
  EXPECT_GT(clamped, 20);  // the clamp was exercised (compressed Jacobians have a negative twist)
}

TEST(SymmetricDirichlet, MeshEnergyIsFourTimesAreaAtAnIsometryAndItsDerivativesMatch) {
  TriMesh m = test::grid_disc(3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) m.V(v, 2) = 0.3 * m.V(v, 0) * m.V(v, 1);  // curved
  const SymmetricDirichletEnergy energy(m);
  MatrixX2d flat = test::grid_disc(3).V.leftCols<2>();
  const SymmetricDirichletEnergy planar(test::grid_disc(3));
  EXPECT_NEAR(planar.value(flat), 4 * planar.surface_area(), 1e-12);
  EXPECT_NEAR(planar.surface_area(), 1.0, 1e-12);
  // Derivatives at a perturbed map of the curved grid.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  MatrixX2d U = 1.2 * flat;
  for (Eigen::Index v = 0; v < U.rows(); ++v) U.row(v) += Eigen::RowVector2d(u(rng), u(rng));
  MatrixX2d G;
  Eigen::SparseMatrix<double> H;
  energy.derivatives(U, G, H);
  ASSERT_EQ(H.rows(), 2 * U.rows());
  const Eigen::MatrixXd Hd = H;
  EXPECT_LT((Hd - Hd.transpose()).norm(), 1e-12 * Hd.norm());
  for (Eigen::Index v = 0; v < U.rows(); ++v) {
    for (int c = 0; c < 2; ++c) {
      const double e = 1e-6;
      MatrixX2d Up = U, Um = U;
      Up(v, c) += e;
      Um(v, c) -= e;
      EXPECT_NEAR(G(v, c), (energy.value(Up) - energy.value(Um)) / (2 * e), 1e-6) << v << " " << c;
    }
  }
  // Here no Jacobian is compressed enough to clamp: H is the exact Hessian.
  const Eigen::Index v = 5;
  for (int c = 0; c < 2; ++c) {
    const double e = 1e-6;
    MatrixX2d Up = U, Um = U, Gp, Gm;
    Eigen::SparseMatrix<double> unused;
    Up(v, c) += e;
    Um(v, c) -= e;
    energy.derivatives(Up, Gp, unused);
    energy.derivatives(Um, Gm, unused);
    const MatrixX2d col = (Gp - Gm) / (2 * e);
    for (Eigen::Index w = 0; w < U.rows(); ++w)
      for (int d = 0; d < 2; ++d) EXPECT_NEAR(Hd(2 * w + d, 2 * v + c), col(w, d), 1e-5) << w << " " << d;
  }
  U.row(0).swap(U.row(1));  // a flipped triangle: E is infinite
  EXPECT_TRUE(std::isinf(energy.value(U)));
}

}  // namespace
}  // namespace unfurl
