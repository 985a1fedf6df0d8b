// limit_factor_threads (factor_threads.h): the thread that factors leaves OpenMP's dynamic adjustment
// on, so CHOLMOD's parallel loops get no more threads than the CPUs free to this process.
#include "core/flatten/energy/factor_threads.h"

#include <gtest/gtest.h>

#include <thread>

#include "core/flatten/energy/sparse_psd_solver.h"

#ifdef UNFURL_HAVE_CHOLMOD
#include <omp.h>
#endif

namespace unfurl {
namespace {

// The Laplacian of an n x n grid plus the identity: positive definite, n^2 unknowns.
Eigen::SparseMatrix<double> grid_system(int n) {
  std::vector<Eigen::Triplet<double>> t;
  auto id = [n](int i, int j) { return i * n + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      t.emplace_back(id(i, j), id(i, j), 1.0);
      if (i + 1 < n)
        t.emplace_back(id(i, j), id(i, j), 1.0), t.emplace_back(id(i + 1, j), id(i + 1, j), 1.0),
            t.emplace_back(id(i, j), id(i + 1, j), -1.0), t.emplace_back(id(i + 1, j), id(i, j), -1.0);
      if (j + 1 < n)
        t.emplace_back(id(i, j), id(i, j), 1.0), t.emplace_back(id(i, j + 1), id(i, j + 1), 1.0),
            t.emplace_back(id(i, j), id(i, j + 1), -1.0), t.emplace_back(id(i, j + 1), id(i, j), -1.0);
    }
  Eigen::SparseMatrix<double> A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST(FactorThreads, ASupernodalFactorisationTurnsOnDynamicThreadsOnItsThread) {
#ifndef UNFURL_HAVE_CHOLMOD
  GTEST_SKIP() << "built without CHOLMOD: no supernodal factor, no OpenMP team";
#else
  // A fresh thread starts with OpenMP's defaults (dynamic adjustment off unless OMP_DYNAMIC says so).
  bool before = true, after = false, factored = false;
  std::thread worker([&] {
    before = omp_get_dynamic() != 0;
    SparsePsdSolver solver(0);  // supernodal whatever the size
    const Eigen::SparseMatrix<double> A = grid_system(20);
    solver.analyze(A);
    factored = solver.supernodal() && solver.factorize(A, 0.0);
    after = omp_get_dynamic() != 0;
  });
  worker.join();
  if (before) GTEST_SKIP() << "OMP_DYNAMIC is set in the environment: nothing to observe";
  EXPECT_TRUE(factored);
  EXPECT_TRUE(after);
#endif
}

}  // namespace
}  // namespace unfurl
