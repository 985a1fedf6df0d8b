// The flat direction of an initial curve (curve_flat_direction.h): the line fitting its flat points
// best, pointing from the first towards the last.
#include "core/flatten/charts/curve_flat_direction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace unfurl {
namespace {

// The sum of squared distances of P's points from the line through their mean along angle a.
double residual(const MatrixX2d& P, double a) {
  const Eigen::RowVector2d mean = P.colwise().mean();
  const Eigen::Vector2d n(-std::sin(a), std::cos(a));
  return ((P.rowwise() - mean) * n).squaredNorm();
}

TEST(CurveFlatDirection, IsTheChordOfPointsOnALine) {
  MatrixX2d P(5, 2);
  for (int i = 0; i < 5; ++i) P.row(i) << 3 + 2.0 * i * i, -1 - 1.0 * i * i;  // unevenly spaced along (2, -1)
  const Eigen::Vector2d d = curve_flat_direction(P);
  EXPECT_NEAR(d.x(), 2 / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(d.y(), -1 / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(curve_flat_direction(P.colwise().reverse()).dot(d), -1.0, 1e-12);  // from first to last
}

TEST(CurveFlatDirection, FitsABentCurveBestWhereTheChordDoesNot) {
  // An L: four points along x, then one step up. The chord (3, 1) is 18 degrees off the fit.
  MatrixX2d P(5, 2);
  P << 0, 0, 1, 0, 2, 0, 3, 0, 3, 1;
  const Eigen::Vector2d d = curve_flat_direction(P);
  const double a = std::atan2(d.y(), d.x());
  for (int k = -1000; k <= 1000; ++k)  // no angle within 90 degrees fits better
    EXPECT_LE(residual(P, a), residual(P, a + k * std::numbers::pi / 4000) + 1e-12);
  EXPECT_GT(d.x(), 0);
  EXPECT_LT(std::abs(a), std::atan2(1.0, 3.0) - 0.05);
}

TEST(CurveFlatDirection, ZeroWithoutTwoDistinctPoints) {
  EXPECT_EQ(curve_flat_direction(MatrixX2d(0, 2)), Eigen::Vector2d::Zero());
  MatrixX2d P(3, 2);
  P << 1, 2, 1, 2, 1, 2;
  EXPECT_EQ(curve_flat_direction(P), Eigen::Vector2d::Zero());
}

TEST(CurveFlatDirection, AClosedCurvePointsTowardsItsFurthestPoint) {
  MatrixX2d P(9, 2);  // an ellipse, long along (1, 1), closed: the last point is the first
  for (int i = 0; i < 9; ++i) {
    const double t = 2 * std::numbers::pi * i / 8;
    P.row(i) << 5 * std::cos(t) - std::sin(t), 5 * std::cos(t) + std::sin(t);
  }
  const Eigen::Vector2d d = curve_flat_direction(P);
  EXPECT_NEAR(std::abs(d.dot(Eigen::Vector2d(1, 1).normalized())), 1.0, 1e-9);
  EXPECT_LT(d.dot(P.row(0).transpose()), 0);  // from the first point (at +(5, 5)) across to the far side
}

}  // namespace
}  // namespace unfurl
