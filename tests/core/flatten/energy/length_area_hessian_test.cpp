// LAE's positive semi-definite Hessian (length_area_hessian.h): it is the exact Hessian of E at an
// isometric development and, at a = 1, wherever every edge is stretched (central differences of the
// analytic gradient); on random meshes and flat points it is positive semi-definite and its
// quadratic form is the sum over edges and triangles written term by term (Gauss-Newton's, the
// stretched edges' exact curvature, the barrier's along the area gradient, and the positive part of
// each triangle's determinant curvature); its exact variant is E + B's Hessian (central differences)
// wherever edges are compressed and triangles held, the projected one that plus a positive
// semi-definite remainder.
#include "core/flatten/energy/length_area_hessian.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/flatten/energy/fold_barrier.h"
#include "core/flatten/energy/length_area_energy.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

Eigen::MatrixXd dense_symmetric(const Eigen::SparseMatrix<double>& lower) {
  const Eigen::MatrixXd L = Eigen::MatrixXd(lower).triangularView<Eigen::Lower>();
  Eigen::MatrixXd H = L + L.transpose();
  H.diagonal() *= 0.5;
  return H;
}

// d(grad E)/dU by central differences of the analytic gradient, unknown 2v + c.
Eigen::MatrixXd fd_hessian(const LengthAreaEnergy& E, const MatrixX2d& U) {
  const Eigen::Index n = U.size();
  Eigen::MatrixXd H(n, n);
  const double h = 1e-6;
  MatrixX2d Gp, Gm;
  for (Eigen::Index k = 0; k < n; ++k) {
    MatrixX2d Up = U, Um = U;
    Up(k / 2, k % 2) += h;
    Um(k / 2, k % 2) -= h;
    E.value_and_gradient(Up, Gp);
    E.value_and_gradient(Um, Gm);
    const Eigen::Map<const Eigen::VectorXd> gp(Gp.data(), n), gm(Gm.data(), n);
    H.col(k) = (gp - gm) / (2 * h);
  }
  return 0.5 * (H + H.transpose());
}

MatrixX2d rigid(const MatrixX2d& X, double angle, Eigen::Vector2d shift) {
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(angle).toRotationMatrix();
  MatrixX2d U = (X * R.transpose()).rowwise() + shift.transpose();
  return U;
}

TEST(LengthAreaHessian, IsTheExactHessianAtAnIsometricDevelopment) {
  const TriMesh m = test::grid_disc(4);  // flat: its own xy is a development
  const MatrixX2d U = rigid(m.V.leftCols<2>(), 0.7, {0.3, -1.2});
  for (double alpha : {0.0, 0.2, 0.5, 1.0}) {
    const LengthAreaEnergy E(m, alpha);
    EXPECT_LT(E.value(U), 1e-28);
    const LengthAreaHessian H(E);
    Eigen::SparseMatrix<double> S;
    H.assemble(U, 0.1, S);
    const Eigen::MatrixXd exact = fd_hessian(E, U), ours = dense_symmetric(S);
    EXPECT_LT((exact - ours).cwiseAbs().maxCoeff(), 1e-6 * exact.cwiseAbs().maxCoeff()) << "alpha " << alpha;
  }
}

TEST(LengthAreaHessian, IsTheExactHessianOfTheLengthTermWhenEveryEdgeIsStretched) {
  const TriMesh m = test::grid_disc(3);
  const MatrixX2d U = rigid(1.5 * m.V.leftCols<2>(), -0.4, {2, 1});  // every edge 1.5 times its length
  const LengthAreaEnergy E(m, 1.0);
  const LengthAreaHessian H(E);
  Eigen::SparseMatrix<double> S;
  H.assemble(U, 0.0, S);
  const Eigen::MatrixXd exact = fd_hessian(E, U), ours = dense_symmetric(S);
  EXPECT_LT((exact - ours).cwiseAbs().maxCoeff(), 1e-6 * exact.cwiseAbs().maxCoeff());
}

TEST(LengthAreaHessian, IsPositiveSemiDefiniteAndTheGaussNewtonSumTermByTerm) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25), height(-0.4, 0.4), unit(-1, 1);
  for (double alpha : {0.0, 0.3, 1.0}) {
    TriMesh m = test::grid_disc(4);
    MatrixX2d U(m.num_vertices(), 2);
    for (int v = 0; v < m.num_vertices(); ++v) {
      m.V(v, 2) = height(rng) / 4;
      U(v, 0) = 0.8 * m.V(v, 0) + jitter(rng) / 4;  // compressed in x, so some edges are compressed
      U(v, 1) = 1.2 * m.V(v, 1) + jitter(rng) / 4;  // and some stretched
    }
    const LengthAreaEnergy E(m, alpha);
    const FoldBarrier B{E.faces(), E.face_area2(), 0.9};  // x0 high enough to hold some triangles
    ASSERT_GT(B.held(U), 0);
    ASSERT_TRUE((signed_double_areas(E.faces(), U).array() > 0).all());
    const LengthAreaHessian H(E);
    Eigen::SparseMatrix<double> S;
    H.assemble(U, B.x0, S);
    const Eigen::MatrixXd ours = dense_symmetric(S);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(ours);
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-12 * eig.eigenvalues().maxCoeff()) << "alpha " << alpha;
    // The quadratic form along a random direction, term by term.
    MatrixX2d dU(U.rows(), 2);
    for (Eigen::Index v = 0; v < U.rows(); ++v) dU.row(v) << unit(rng), unit(rng);
    double expected = 0;
    const Eigen::MatrixX2i& edges = E.edges();
    for (Eigen::Index e = 0; e < edges.rows(); ++e) {
      const Eigen::Vector2d d = U.row(edges(e, 0)) - U.row(edges(e, 1)), dd = dU.row(edges(e, 0)) - dU.row(edges(e, 1));
      const double L2 = E.edge_length2()[e], s = d.squaredNorm() - L2, c = 4 * alpha / L2;
      const double ds = 2 * d.dot(dd);  // the derivative of s along dU
      expected += c * (2 * ds * ds + 4 * std::max(s, 0.0) * dd.squaredNorm());
    }
    const Eigen::VectorXd D0 = signed_double_areas(E.faces(), U);
    const double h = 1e-5;
    const Eigen::VectorXd dD =
        (signed_double_areas(E.faces(), U + h * dU) - signed_double_areas(E.faces(), U - h * dU)) / (2 * h);
    for (Eigen::Index t = 0; t < D0.size(); ++t) {
      const double A2 = E.face_area2()[t], x = D0[t] / A2;
      double w = 2 * 3 * (1 - alpha) / A2, kappa = 2 * 3 * (1 - alpha) / A2 * (D0[t] - A2);
      if (x < B.x0) {
        w += A2 * (1 - std::log(x / B.x0)) / (D0[t] * D0[t]);
        kappa += A2 * std::log(x / B.x0) / D0[t];
      }
      expected += w * dD[t] * dD[t];
      // The positive part of kappa times the determinant's Hessian: |kappa| (|de1|^2 + |de2|^2) / 2
      // + kappa det(de1, de2), for the changes de1, de2 of the triangle's edge vectors.
      const int i = E.faces()(t, 0), j = E.faces()(t, 1), k = E.faces()(t, 2);
      const Eigen::Vector2d e1 = dU.row(j) - dU.row(i), e2 = dU.row(k) - dU.row(i);
      expected +=
          0.5 * std::abs(kappa) * (e1.squaredNorm() + e2.squaredNorm()) + kappa * (e1.x() * e2.y() - e1.y() * e2.x());
    }
    const Eigen::Map<const Eigen::VectorXd> du(dU.data(), dU.size());
    EXPECT_NEAR(du.dot(ours * du), expected, 1e-9 * expected) << "alpha " << alpha;
  }
}

TEST(LengthAreaHessian, ExactCurvatureIsTheHessianOfEnergyPlusBarrierByCentralDifferences) {
  // Compressed and stretched edges and triangles held by the barrier, where the projected matrix
  // drops curvature: the exact one keeps it all, for either barrier shape.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25), height(-0.4, 0.4);
  for (const FoldBarrier::Shape shape : {FoldBarrier::Shape::Smooth, FoldBarrier::Shape::LogSquared})
    for (double alpha : {0.0, 0.3, 1.0}) {
      TriMesh m = test::grid_disc(4);
      MatrixX2d U(m.num_vertices(), 2);
      for (int v = 0; v < m.num_vertices(); ++v) {
        m.V(v, 2) = height(rng) / 4;
        U(v, 0) = 0.8 * m.V(v, 0) + jitter(rng) / 4;
        U(v, 1) = 1.2 * m.V(v, 1) + jitter(rng) / 4;
      }
      const LengthAreaEnergy E(m, alpha);
      const FoldBarrier B{E.faces(), E.face_area2(), 0.9, shape};
      ASSERT_GT(B.held(U), 0);
      ASSERT_TRUE((signed_double_areas(E.faces(), U).array() > 0).all());
      const Eigen::Index n = U.size();
      Eigen::MatrixXd fd(n, n);
      const double h = 1e-6;
      for (Eigen::Index k = 0; k < n; ++k) {
        MatrixX2d Up = U, Um = U, Gp, Gm;
        Up(k / 2, k % 2) += h;
        Um(k / 2, k % 2) -= h;
        E.value_and_gradient(Up, Gp);
        B.value(Up, &Gp);
        E.value_and_gradient(Um, Gm);
        B.value(Um, &Gm);
        const Eigen::Map<const Eigen::VectorXd> gp(Gp.data(), n), gm(Gm.data(), n);
        fd.col(k) = (gp - gm) / (2 * h);
      }
      fd = 0.5 * (fd + fd.transpose()).eval();
      const LengthAreaHessian H(E);
      Eigen::SparseMatrix<double> S, P;
      H.assemble(U, B.x0, shape, LengthAreaHessian::Curvature::Exact, S);
      H.assemble(U, B.x0, shape, LengthAreaHessian::Curvature::Projected, P);
      const Eigen::MatrixXd exact = dense_symmetric(S), projected = dense_symmetric(P);
      EXPECT_LT((exact - fd).cwiseAbs().maxCoeff(), 1e-6 * fd.cwiseAbs().maxCoeff()) << "alpha " << alpha;
      // What the projection dropped is positive semi-definite and not zero here.
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dropped(projected - exact);
      EXPECT_GT(dropped.eigenvalues().minCoeff(), -1e-9 * dropped.eigenvalues().cwiseAbs().maxCoeff());
      EXPECT_GT(dropped.eigenvalues().maxCoeff(), 1e-6 * fd.cwiseAbs().maxCoeff());
    }
}

}  // namespace
}  // namespace unfurl
