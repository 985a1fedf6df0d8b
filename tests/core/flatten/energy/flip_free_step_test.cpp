// The flip-free step bound (flip_free_step.h): known roots of quadratics, including the cases where
// the textbook formula cancels, and on meshes the bound is tight: every triangle keeps positive area
// just short of it and one reaches zero at it.
#include "core/flatten/energy/flip_free_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/error.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double min_doubled_area(const MatrixX3i& F, const MatrixX2d& U) {
  double m = kInf;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d e = U.row(F(f, 1)) - U.row(F(f, 0)), g = U.row(F(f, 2)) - U.row(F(f, 0));
    m = std::min(m, e.x() * g.y() - e.y() * g.x());
  }
  return m;
}

TEST(SmallestPositiveRoot, KnownQuadratics) {
  EXPECT_DOUBLE_EQ(smallest_positive_root(6, -5, 1), 2.0);  // (s - 2)(s - 3)
  EXPECT_DOUBLE_EQ(smallest_positive_root(1, 0, -1), 1.0);  // 1 - s^2: one positive, one negative root
  EXPECT_DOUBLE_EQ(smallest_positive_root(2, -1, 0), 2.0);  // linear
  EXPECT_EQ(smallest_positive_root(1, 0, 1), kInf);         // 1 + s^2 never vanishes
  EXPECT_EQ(smallest_positive_root(6, 5, 1), kInf);         // roots -2 and -3
  EXPECT_EQ(smallest_positive_root(1, 1, 0), kInf);         // growing linearly
  EXPECT_EQ(smallest_positive_root(0, -1, 1), 0.0);         // already zero
  EXPECT_EQ(smallest_positive_root(-1, 3, 1), 0.0);         // already negative
  EXPECT_DOUBLE_EQ(smallest_positive_root(1, -2, 1), 1.0);  // double root (1 - s)^2
}

TEST(SmallestPositiveRoot, NearlyLinearQuadraticsKeepTheirSmallRoot) {
  // 1 - s + 1e-20 s^2: the textbook (-c1 - sqrt(disc)) / (2 c2) gives 0 / 0 or garbage; the root is 1 + 1e-20.
  EXPECT_DOUBLE_EQ(smallest_positive_root(1, -1, 1e-20), 1.0);
  EXPECT_DOUBLE_EQ(smallest_positive_root(1, -1, -1e-20), 1.0);
  // Roots 1e-8 and 1e8: s^2 - (1e8 + 1e-8) s + 1.
  EXPECT_NEAR(smallest_positive_root(1, -(1e8 + 1e-8), 1), 1e-8, 1e-22);
  // A double root that rounding lifted off zero still stops the step there; a real gap does not.
  EXPECT_DOUBLE_EQ(smallest_positive_root(1, -2, 1 + 1e-14), 1 / (1 + 1e-14));
  EXPECT_EQ(smallest_positive_root(1, -2, 1.01), kInf);
}

TEST(MaxFlipFreeStep, ATriangleCollapsesWhereItsAreaQuadraticVanishes) {
  MatrixX3i F(1, 3);
  F << 0, 1, 2;
  MatrixX2d U(3, 2), dU = MatrixX2d::Zero(3, 2);
  U << 0, 0, 1, 0, 0, 1;
  dU.row(2) << 0, -1;  // the apex moves down onto the base: 2A(s) = 1 - s
  EXPECT_DOUBLE_EQ(max_flip_free_step(F, U, dU), 1.0);
  dU = -U;  // shrinking to the origin: 2A(s) = (1 - s)^2
  EXPECT_DOUBLE_EQ(max_flip_free_step(F, U, dU), 1.0);
  dU << 0, 0, 0, 1, -1, 0;  // the linearised rotation: 2A(s) = 1 + s^2, never zero
  EXPECT_EQ(max_flip_free_step(F, U, dU), kInf);
  U.row(2) << 1, 0;  // degenerate at the start
  EXPECT_EQ(max_flip_free_step(F, U, dU), 0.0);
}

TEST(MaxFlipFreeStep, IsTightOnARandomDirectionOverAGrid) {
  const TriMesh m = test::grid_disc(8);
  MatrixX2d U = m.V.leftCols<2>();
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    MatrixX2d dU(U.rows(), 2);
    for (Eigen::Index i = 0; i < dU.rows(); ++i) dU.row(i) << n(rng), n(rng);
    const double t = max_flip_free_step(m.F, U, dU);
    ASSERT_TRUE(std::isfinite(t)) << trial;
    ASSERT_GT(t, 0) << trial;
    const MatrixX2d before = U + (1 - 1e-9) * t * dU, at = U + t * dU;
    EXPECT_GT(min_doubled_area(m.F, before), 0) << trial;
    EXPECT_NEAR(min_doubled_area(m.F, at), 0, 1e-12) << trial;
  }
}

// A method's own fold (a triangle clockwise at the start) does not hold the step: the bound is the
// first zero of the triangles positive at the start, and 0 from max_flip_free_step.
TEST(MaxStepKeepingPositive, HoldsOnlyTheTrianglesPositiveAtTheStart) {
  MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  MatrixX2d U(4, 2), dU = MatrixX2d::Zero(4, 2);
  U << 0, 0, 1, 0, 0, 1, 1, 1;  // triangle 0 counter-clockwise (2A = 1), triangle 1 clockwise (2A = -1)
  dU.row(2) << 0, -0.25;        // the apex of triangle 0 moves down: 2A(s) = 1 - s / 4, zero at s = 4
  EXPECT_EQ(max_flip_free_step(F, U, dU), 0.0);
  EXPECT_DOUBLE_EQ(max_step_keeping_positive(F, U, dU), 4.0);
  U.col(0) *= -1;  // mirrored: triangle 1 is the positive one, and its 2A(s) = 1 - s / 4 too
  EXPECT_EQ(max_flip_free_step(F, U, dU), 0.0);
  EXPECT_DOUBLE_EQ(max_step_keeping_positive(F, U, dU), 4.0);
  dU.row(2) << 0, 0.25;  // now it grows and triangle 0, clockwise, is not held: no bound
  EXPECT_EQ(max_step_keeping_positive(F, U, dU), kInf);
  EXPECT_THROW(max_step_keeping_positive(F, U, MatrixX2d::Zero(3, 2)), InvalidInput);
}

TEST(MaxFlipFreeStep, RefusesMismatchedShapesAndIndices) {
  const TriMesh m = test::grid_disc(2);
  const MatrixX2d U = m.V.leftCols<2>();
  EXPECT_THROW(max_flip_free_step(m.F, U, MatrixX2d::Zero(3, 2)), InvalidInput);
  MatrixX3i F = m.F;
  F(0, 0) = 99;
  EXPECT_THROW(max_flip_free_step(F, U, MatrixX2d::Zero(U.rows(), 2)), InvalidInput);
}

}  // namespace
}  // namespace unfurl
