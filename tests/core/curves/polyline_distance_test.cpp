#include "core/curves/polyline_distance.h"

#include <gtest/gtest.h>

#include <random>

#include "core/curves/curve_meshes.h"

namespace unfurl {
namespace {

TEST(PolylineDistance, EqualsTheBruteForceDistanceToAClosedWigglyLoop) {
  const int n = 200;
  MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    P.row(i) << 10 * std::cos(a), 10 * std::sin(a), std::sin(7 * a);
  }
  const PolylineDistance d(P, true);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-14, 14);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng) / 4);
    EXPECT_NEAR(d.nearest(x).distance, test::distance_to_polyline(x, P, true), 1e-12);
    const PolylineNearest r = d.nearest(x, 1.0);
    const double exact = test::distance_to_polyline(x, P, true);
    EXPECT_EQ(d.within(x, 1.0), exact <= 1.0);
    if (exact <= 1.0)
      EXPECT_NEAR(r.distance, exact, 1e-12);
    else
      EXPECT_EQ(r.distance, INFINITY);
  }
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

// Largest distance from the polyline of points sampled every 1/2000 of the segment, by brute force.
double sampled_segment_deviation(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, const MatrixX3d& P, bool closed) {
  double d = 0;
  for (int k = 0; k <= 2000; ++k) d = std::max(d, test::distance_to_polyline(x0 + (k / 2000.0) * (x1 - x0), P, closed));
  return d;
}

TEST(PolylineDistance, ASegmentIsWithinExactlyWhenItsFarthestPointIs) {
  // A right-angled corner: the chord across it leaves the envelope in its middle while its ends are on
  // the polyline.
  MatrixX3d P(3, 3);
  P << 4, 0, 0, 0, 0, 0, 0, 4, 0;
  const PolylineDistance d(P, false);
  const Eigen::Vector3d a(2, 0, 0), b(0, 2, 0);
  int hint = -1;
  EXPECT_TRUE(d.within(a, 0.5, hint) && d.within(b, 0.5, hint));
  EXPECT_NEAR(d.segment_deviation(a, b, 1e-9), 1.0, 1e-8);  // the chord's middle (1, 1, 0)
  EXPECT_FALSE(d.segment_within(a, b, 0.99, hint));
  EXPECT_TRUE(d.segment_within(a, b, 1.01, hint));
  // Random segments near a wiggly loop: the exact test agrees with dense sampling.
  const int n = 60;
  MatrixX3d Q(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    Q.row(i) << 10 * std::cos(t), 10 * std::sin(t), std::sin(5 * t);
  }
  const PolylineDistance dq(Q, true, 1.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5), ang(0, 2 * M_PI);
  int inside = 0, outside = 0;
  for (int k = 0; k < 100; ++k) {
    const double t = ang(rng);
    const Eigen::Vector3d x0 = Eigen::Vector3d(10 * std::cos(t), 10 * std::sin(t), 0) + 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d x1 = x0 + 1.5 * Eigen::Vector3d(u(rng), u(rng), u(rng) / 3);
    const double exact = sampled_segment_deviation(x0, x1, Q, true);
    EXPECT_NEAR(dq.segment_deviation(x0, x1, 1e-9), exact, 3e-3);  // sampling error <= 1/4000 of the length
    int h = k % 3 == 0 ? -1 : static_cast<int>(k % n);
    const bool in = dq.segment_within(x0, x1, 1.0, h);
    if (std::abs(exact - 1.0) > 3e-3) {
      EXPECT_EQ(in, exact < 1.0) << "segment " << k << " deviation " << exact;
      (exact < 1.0 ? inside : outside) += 1;
    }
  }
  EXPECT_GT(inside, 10);
  EXPECT_GT(outside, 10);
}

}  // namespace
}  // namespace unfurl
