// SparsePsdSolver (sparse_psd_solver.h): the simplicial and the supernodal factor solve the same
// shifted system to round-off, the default takes the supernodal one from kSupernodalFrom unknowns
// (where the build has CHOLMOD), and a matrix that is not positive definite is not factored.
#include "core/flatten/energy/sparse_psd_solver.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

namespace unfurl {
namespace {

// The graph Laplacian of a k x k grid of nodes, each with two unknowns (2 node + c), as a mesh
// method's Hessian is laid out: positive semi-definite, constants in its null space.
Eigen::SparseMatrix<double> grid_laplacian(int k) {
  std::vector<Eigen::Triplet<double>> t;
  auto node = [k](int i, int j) { return i * k + j; };
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      for (const auto& [di, dj] : {std::pair{1, 0}, {0, 1}}) {
        if (i + di >= k || j + dj >= k) continue;
        const int a = node(i, j), b = node(i + di, j + dj);
        for (int c = 0; c < 2; ++c) {
          t.emplace_back(2 * a + c, 2 * a + c, 1.0);
          t.emplace_back(2 * b + c, 2 * b + c, 1.0);
          t.emplace_back(2 * a + c, 2 * b + c, -1.0);
          t.emplace_back(2 * b + c, 2 * a + c, -1.0);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> L(2 * k * k, 2 * k * k);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

Eigen::VectorXd random_vector(Eigen::Index n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) b[i] = u(rng);
  return b;
}

TEST(SparsePsdSolver, SimplicialAndSupernodalFactorsSolveTheSameShiftedSystem) {
  const Eigen::SparseMatrix<double> L = grid_laplacian(64);  // 8192 unknowns
  const Eigen::VectorXd b = random_vector(L.rows());
  const double shift = 0.5;
  Eigen::SparseMatrix<double> shifted = L;
  for (Eigen::Index i = 0; i < L.rows(); ++i) shifted.coeffRef(i, i) += shift;
  Eigen::VectorXd x_simplicial, x_supernodal;
  SparsePsdSolver simplicial(std::numeric_limits<Eigen::Index>::max()), supernodal(0);
  simplicial.analyze(L);
  supernodal.analyze(L);
  EXPECT_FALSE(simplicial.supernodal());
  ASSERT_TRUE(simplicial.factorize(L, shift));
  ASSERT_TRUE(supernodal.factorize(L, shift));
  ASSERT_TRUE(simplicial.solve(b, x_simplicial));
  ASSERT_TRUE(supernodal.solve(b, x_supernodal));
  EXPECT_LE((shifted * x_simplicial - b).norm(), 1e-12 * b.norm());
  EXPECT_LE((shifted * x_supernodal - b).norm(), 1e-12 * b.norm());
  EXPECT_LE((x_simplicial - x_supernodal).norm(), 1e-12 * x_simplicial.norm());
}

TEST(SparsePsdSolver, TheDefaultTakesTheSupernodalFactorFromItsThreshold) {
  SparsePsdSolver below, from, any(0);
  below.analyze(grid_laplacian(16));  // 512 unknowns
  EXPECT_FALSE(below.supernodal());
  const Eigen::SparseMatrix<double> big = grid_laplacian(64);
  ASSERT_GE(big.rows(), SparsePsdSolver::kSupernodalFrom);
  from.analyze(big);
  any.analyze(big);
  // Supernodal exactly where the build has CHOLMOD (then a threshold of 0 takes it too).
  EXPECT_EQ(from.supernodal(), any.supernodal());
}

TEST(SparsePsdSolver, AMatrixThatIsNotPositiveDefiniteIsNotFactored) {
  const Eigen::SparseMatrix<double> L = grid_laplacian(8);
  for (const Eigen::Index from : {std::numeric_limits<Eigen::Index>::max(), Eigen::Index{0}}) {
    SparsePsdSolver s(from);
    s.analyze(L);
    EXPECT_FALSE(s.factorize(L, -0.5)) << "L - I/2 has negative eigenvalues";
    Eigen::VectorXd x;
    EXPECT_FALSE(s.solve(random_vector(L.rows()), x)) << "no factor to solve with";
    EXPECT_TRUE(s.factorize(L, 0.5));
  }
  SparsePsdSolver never_analyzed;
  EXPECT_FALSE(never_analyzed.factorize(L, 1.0));
}

}  // namespace
}  // namespace unfurl
