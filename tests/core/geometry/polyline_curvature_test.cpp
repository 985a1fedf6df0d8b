#include "core/geometry/polyline_curvature.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace unfurl {
namespace {

constexpr double kPi = std::numbers::pi;

// n points of the circle of polar angle theta on the sphere of radius R, with outward normals.
void sphere_circle(double R, double theta, int n, MatrixX3d& P, MatrixX3d& N) {
  P.resize(n, 3);
  N.resize(n, 3);
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * kPi * k / n;
    N.row(k) << std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta);
    P.row(k) = R * N.row(k);
  }
}

TEST(PolylineCurvature, PlaneCircleHasCurvatureOneOverRadius) {
  const int n = 400;
  MatrixX3d P(n, 3), N(n, 3);
  for (int k = 0; k < n; ++k) {
    P.row(k) << 30 * std::cos(2 * kPi * k / n), 30 * std::sin(2 * kPi * k / n), 0;
    N.row(k) << 0, 0, 2;  // any length
  }
  const PolylineCurvature c = polyline_geodesic_curvature(P, N, true);
  EXPECT_NEAR(c.kg.minCoeff(), 1 / 30.0, 1e-5);
  EXPECT_NEAR(c.kg.maxCoeff(), 1 / 30.0, 1e-5);
  EXPECT_NEAR(c.total_turning, 2 * kPi, 1e-9);
  N.col(2) *= -1;  // seen from below the curve turns right
  EXPECT_NEAR(polyline_geodesic_curvature(P, N, true).kg.maxCoeff(), -1 / 30.0, 1e-5);
}

// A circle of polar angle theta on a sphere: k_g = cot(theta) / R (a great circle, theta = 90
// degrees, is a geodesic), and Gauss-Bonnet gives total turning 2 pi - K * cap area = 2 pi cos(theta).
// The discrete values converge at order 2 in the point spacing.
TEST(PolylineCurvature, SphereCirclesConvergeToCotThetaOverRAndGaussBonnet) {
  const double R = 50;
  for (double theta : {0.3, 0.9, kPi / 2}) {
    double previous = INFINITY;
    for (int n : {32, 64, 128}) {
      MatrixX3d P, N;
      sphere_circle(R, theta, n, P, N);
      const PolylineCurvature c = polyline_geodesic_curvature(P, N, true);
      const double exact = std::cos(theta) / std::sin(theta) / R;
      const double err = std::abs(c.kg.mean() - exact) + std::abs(c.total_turning - 2 * kPi * std::cos(theta)) / R;
      EXPECT_NEAR(c.kg.maxCoeff() - c.kg.minCoeff(), 0, 1e-12);
      if (theta == kPi / 2) {
        EXPECT_NEAR(c.mean_abs_kg, 0, 1e-15);
      } else {
        EXPECT_LT(err, previous / 3.5) << theta << " " << n;  // about 4 per halving
      }
      previous = err;
    }
  }
}

TEST(PolylineCurvature, OpenEndsAndZeroChordsAreUndefined) {
  MatrixX3d P(4, 3), N = MatrixX3d::Zero(4, 3);
  P << 0, 0, 0, 1, 0, 0, 1, 0, 0, 2, 1, 0;
  N.col(2).setOnes();
  const PolylineCurvature c = polyline_geodesic_curvature(P, N, false);
  EXPECT_TRUE(std::isnan(c.kg[0]));
  EXPECT_TRUE(std::isnan(c.kg[3]));
  EXPECT_TRUE(std::isnan(c.kg[1]));  // chord 1-2 has zero length
  EXPECT_TRUE(std::isnan(c.kg[2]));
  EXPECT_EQ(c.mean_abs_kg, 0);
}

TEST(PolylineCurvature, BadInputIsRejected) {
  MatrixX3d P = MatrixX3d::Random(5, 3), N = MatrixX3d::Ones(5, 3);
  EXPECT_THROW(polyline_geodesic_curvature(P.topRows(2), N.topRows(2), false), InvalidInput);
  EXPECT_THROW(polyline_geodesic_curvature(P, N.topRows(4), false), InvalidInput);
  MatrixX3d Z = N;
  Z.row(2).setZero();
  EXPECT_THROW(polyline_geodesic_curvature(P, Z, false), InvalidInput);
  P(1, 1) = NAN;
  EXPECT_THROW(polyline_geodesic_curvature(P, N, false), InvalidInput);
}

}  // namespace
}  // namespace unfurl
