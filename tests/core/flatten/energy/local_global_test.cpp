#include "core/flatten/energy/local_global.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace unfurl {
namespace {

// ARAP-style terms of a planar triangle fan: a regular hexagon around a centre, one group per
// triangle, one term per side with unit weight and e = the side in the plane (an exact target).
struct Fan {
  MatrixX2d X;  // the exact positions
  LocalGlobalTerms terms;
};

Fan hexagon_fan() {
  Fan f;
  f.X.resize(7, 2);
  f.X.row(0) << 0, 0;
  for (int k = 0; k < 6; ++k) f.X.row(k + 1) << std::cos(k * M_PI / 3), std::sin(k * M_PI / 3);
  f.terms.group_start.push_back(0);
  for (int k = 0; k < 6; ++k) {
    const int v[3] = {0, 1 + k, 1 + (k + 1) % 6};
    for (int s = 0; s < 3; ++s) {
      const int a = v[(s + 1) % 3], b = v[(s + 2) % 3];
      f.terms.a.push_back(a);
      f.terms.b.push_back(b);
      f.terms.w.push_back(1.0);
      f.terms.e.push_back((f.X.row(a) - f.X.row(b)).transpose());
    }
    f.terms.group_start.push_back(f.terms.num_terms());
  }
  return f;
}

TEST(LocalGlobal, EnergyIsZeroForAnyRigidMotionOfTheTarget) {
  const Fan f = hexagon_fan();
  Eigen::Matrix2d R;
  const double t = 0.7;
  R << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  MatrixX2d U = (f.X * R.transpose()).rowwise() + Eigen::RowVector2d(3, -2);
  std::vector<Eigen::Matrix2d> rot;
  EXPECT_NEAR(local_global_energy(f.terms, U, &rot), 0, 1e-24);
  ASSERT_EQ(rot.size(), 6u);
  for (const Eigen::Matrix2d& r : rot) EXPECT_LT((r - R).norm(), 1e-12);
  // A stretch costs: E = sum of squared side errors at the best rotation.
  EXPECT_GT(local_global_energy(f.terms, 1.1 * f.X), 1e-3);
}

// The fan's target with every corner but the centre moved by Gaussian noise (standard deviation sigma).
MatrixX2d noisy_start(const Fan& f, unsigned seed, double sigma) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, sigma);
  MatrixX2d U0 = f.X;
  for (Eigen::Index i = 1; i < U0.rows(); ++i) U0.row(i) += Eigen::RowVector2d(noise(rng), noise(rng));
  return U0;
}

// The fan's seven points free but the centre, which holds the translation.
std::vector<bool> centre_fixed() {
  std::vector<bool> free(7, true);
  free[0] = false;
  return free;
}

TEST(LocalGlobal, RecoversTheTargetFromANoisyStartWithMonotoneEnergy) {
  const Fan f = hexagon_fan();
  const MatrixX2d U0 = noisy_start(f, 7, 0.15);
  const LocalGlobalSolver solver(f.terms, 7, centre_fixed());
  ASSERT_TRUE(solver.factored());
  EXPECT_EQ(solver.num_free(), 6);
  const LocalGlobalResult r =
      solver.solve(U0, {.max_iterations = 500, .energy_tolerance = 1e-14, .energy_floor = 1e-20});
  ASSERT_TRUE(r.converged());
  ASSERT_GE(r.energy.size(), 2u);
  for (size_t k = 1; k < r.energy.size(); ++k) EXPECT_LE(r.energy[k], r.energy[k - 1] * (1 + 1e-12)) << k;
  EXPECT_LT(r.energy.back(), 1e-10);
  EXPECT_EQ(r.U.row(0), U0.row(0));  // the fixed point kept its value
  // The result is a rigid motion of the target: every side length is kept.
  for (int t = 0; t < f.terms.num_terms(); ++t)
    EXPECT_NEAR((r.U.row(f.terms.a[t]) - r.U.row(f.terms.b[t])).norm(), f.terms.e[t].norm(), 1e-5);
}

// Keeping Anderson's history across rejected mixes changes the path, not the fixed point: from the
// same noisy start both rules reach the exact target with energy that never rises.
TEST(LocalGlobal, KeepingTheHistoryOnRejectReachesTheSameMinimumMonotonically) {
  const Fan f = hexagon_fan();
  const MatrixX2d U0 = noisy_start(f, 11, 0.2);
  const LocalGlobalSolver solver(f.terms, 7, centre_fixed());
  for (const bool restart : {true, false}) {
    SCOPED_TRACE(restart);
    LocalGlobalOptions o{.max_iterations = 500, .energy_tolerance = 1e-14, .energy_floor = 1e-20};
    o.restart_on_reject = restart;
    const LocalGlobalResult r = solver.solve(U0, o);
    ASSERT_TRUE(r.converged());
    for (size_t k = 1; k < r.energy.size(); ++k) EXPECT_LE(r.energy[k], r.energy[k - 1] * (1 + 1e-12)) << k;
    EXPECT_LT(r.energy.back(), 1e-10);
    EXPECT_EQ(r.bounded_steps, 0);
  }
}

// A step bound that admits a quarter of every step: each iterate is the start moved a quarter of the
// way to the unbounded one, E still never rises, and the result says every step was shortened.
TEST(LocalGlobal, AStepBoundShortensEveryStepAndEnergyStillFalls) {
  const Fan f = hexagon_fan();
  MatrixX2d U0 = f.X;
  U0.row(2) += Eigen::RowVector2d(0.3, -0.2);
  const LocalGlobalSolver solver(f.terms, 7, centre_fixed());
  LocalGlobalOptions plain{.max_iterations = 1, .energy_tolerance = 0};
  plain.anderson_window = 0;
  const LocalGlobalResult whole = solver.solve(U0, plain);
  LocalGlobalOptions quarter = plain;
  quarter.step_bound = [](const MatrixX2d&, const MatrixX2d&) { return 0.25; };
  const LocalGlobalResult part = solver.solve(U0, quarter);
  EXPECT_EQ(part.bounded_steps, 1);
  EXPECT_TRUE(part.last_bounded);
  EXPECT_LT((part.U - (U0 + 0.25 * (whole.U - U0))).cwiseAbs().maxCoeff(), 1e-14);
  quarter.max_iterations = 50;
  quarter.anderson_window = 6;
  const LocalGlobalResult many = solver.solve(U0, quarter);
  EXPECT_EQ(many.bounded_steps, many.iterations);
  for (size_t k = 1; k < many.energy.size(); ++k) EXPECT_LE(many.energy[k], many.energy[k - 1] * (1 + 1e-12)) << k;
  EXPECT_LT(many.energy.back(), many.energy.front());
}

TEST(LocalGlobal, TheFactorIsReusedForANewStartAndAnotherRule) {
  const Fan f = hexagon_fan();
  const LocalGlobalSolver solver(f.terms, 7, centre_fixed());
  MatrixX2d U0 = f.X;
  U0.row(2) += Eigen::RowVector2d(0.3, -0.2);
  U0.row(5) += Eigen::RowVector2d(-0.25, 0.1);
  const LocalGlobalResult one = solver.solve(U0, {.max_iterations = 3, .energy_tolerance = 0});
  EXPECT_EQ(one.iterations, 3);
  EXPECT_EQ(one.stop, LocalGlobalResult::Stop::MaxIterations);
  const LocalGlobalResult two =
      solver.solve(one.U, {.max_iterations = 200, .energy_tolerance = 1e-12, .energy_floor = 1e-20});
  EXPECT_TRUE(two.converged());
  EXPECT_DOUBLE_EQ(two.energy.front(), one.energy.back());  // continues where the first stopped
  EXPECT_LT(two.energy.back(), one.energy.back());
}

TEST(LocalGlobal, HooksSeeEveryIterateAndMayCancel) {
  const Fan f = hexagon_fan();
  const LocalGlobalSolver solver(f.terms, 7, centre_fixed());
  int before = 0, after = 0;
  LocalGlobalOptions o{.max_iterations = 4, .energy_tolerance = 0};
  o.before_iterate = [&](int n) { EXPECT_EQ(n, ++before); };
  o.on_iterate = [&](int n, const MatrixX2d& U, double E) {
    EXPECT_EQ(n, ++after);
    EXPECT_DOUBLE_EQ(local_global_energy(f.terms, U), E);
  };
  MatrixX2d U0 = f.X;
  U0.row(3) += Eigen::RowVector2d(0.2, 0.2);
  const LocalGlobalResult r = solver.solve(U0, o);
  EXPECT_EQ(r.iterations, 4);
  EXPECT_EQ(before, r.iterations);
  EXPECT_EQ(after, r.iterations);
  o.on_iterate = {};
  o.before_iterate = [](int n) {
    if (n == 2) throw std::runtime_error("cancelled");
  };
  EXPECT_THROW(solver.solve(U0, o), std::runtime_error);
}

TEST(LocalGlobal, ASingularSystemIsReportedNotSolved) {
  const Fan f = hexagon_fan();
  // Every point free: nothing fixes the translation, the Laplacian is singular.
  const std::vector<bool> all(7, true);
  // A point in no term that is free makes a zero row.
  LocalGlobalTerms t = f.terms;
  std::vector<bool> free(8, true);
  free[0] = false;
  const LocalGlobalSolver lonely(t, 8, free);
  EXPECT_FALSE(lonely.factored());
  MatrixX2d U = MatrixX2d::Zero(8, 2);
  U.topRows(7) = 1.2 * f.X;
  EXPECT_EQ(lonely.solve(U).stop, LocalGlobalResult::Stop::SolveFailed);
  const LocalGlobalSolver floating(f.terms, 7, all);
  EXPECT_FALSE(floating.factored());
}

TEST(LocalGlobal, NothingToMoveOrAMetFloorReturnsTheStart) {
  const Fan f = hexagon_fan();
  const LocalGlobalSolver fixed(f.terms, 7, std::vector<bool>(7, false));
  const LocalGlobalResult r = fixed.solve(1.5 * f.X);
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.U, 1.5 * f.X);
  std::vector<bool> free(7, true);
  free[0] = false;
  const LocalGlobalSolver s(f.terms, 7, free);
  const LocalGlobalResult exact = s.solve(f.X, {.energy_floor = 1e-20});
  EXPECT_EQ(exact.iterations, 0);
  EXPECT_TRUE(exact.converged());
}

// solve_laplacian solves L X = b over the free points: L X, evaluated term by term with the fixed
// points at 0, gives b back at every free point; the fixed rows of U are left alone; a wrong size or
// a singular system is reported.
TEST(LocalGlobal, SolveLaplacianSolvesTheGlobalStepsSystem) {
  const Fan f = hexagon_fan();
  std::vector<bool> free(7, true);
  free[3] = false;
  const LocalGlobalSolver s(f.terms, 7, free);
  ASSERT_TRUE(s.factored());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-1, 1);
  MatrixX2d b(7, 2);
  for (int p = 0; p < 7; ++p) b.row(p) << d(rng), d(rng);
  MatrixX2d U = MatrixX2d::Constant(7, 2, 5.0);
  ASSERT_TRUE(s.solve_laplacian(b, U));
  EXPECT_EQ(U(3, 0), 5.0);
  EXPECT_EQ(U(3, 1), 5.0);
  MatrixX2d X = U;
  X.row(3).setZero();  // L acts on the free values only
  MatrixX2d LX = MatrixX2d::Zero(7, 2);
  for (int t = 0; t < f.terms.num_terms(); ++t) {
    const int a = f.terms.a[static_cast<size_t>(t)], bb = f.terms.b[static_cast<size_t>(t)];
    const Eigen::RowVector2d g = f.terms.w[static_cast<size_t>(t)] * (X.row(a) - X.row(bb));
    LX.row(a) += g;
    LX.row(bb) -= g;
  }
  for (int p = 0; p < 7; ++p) {
    if (p == 3) continue;
    EXPECT_NEAR(LX(p, 0), b(p, 0), 1e-12) << p;
    EXPECT_NEAR(LX(p, 1), b(p, 1), 1e-12) << p;
  }
  MatrixX2d V = U;
  EXPECT_FALSE(s.solve_laplacian(MatrixX2d::Zero(6, 2), V));
  EXPECT_EQ(V, U);
  const LocalGlobalSolver singular(f.terms, 7, std::vector<bool>(7, true));  // nothing held
  EXPECT_FALSE(singular.factored());
  EXPECT_FALSE(singular.solve_laplacian(b, V));
}

}  // namespace
}  // namespace unfurl
