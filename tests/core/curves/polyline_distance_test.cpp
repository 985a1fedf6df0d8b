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

// The shortcuts of segment_within (a cover by the capsules about the hint or about a segment found
// along the polyline from it, a point beyond the radius) give the answer of the cover by every capsule
// (no hint: the grid's candidates only), whatever the hint: near the segment, stale, far along the
// polyline. The loop is wavy (30 waves, 3 high on a radius of 40) so that segments crossing between
// its flanks need capsules far apart along it.
TEST(PolylineDistance, ASegmentsAnswerIsTheFullCoversWhateverTheHint) {
  const int n = 900;
  MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double r = 40 + 3 * std::sin(30 * t);
    P.row(i) << r * std::cos(t), r * std::sin(t), 0.3 * std::sin(7 * t);
  }
  for (const double radius : {1.0, 3.0}) {
    const PolylineDistance d(P, true, radius);
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-1, 1), ang(0, 2 * M_PI);
    int inside = 0, outside = 0;
    for (int k = 0; k < 200; ++k) {
      const double t = ang(rng);
      const double r = 40 + 3 * std::sin(30 * t);
      const Eigen::Vector3d x0 =
          Eigen::Vector3d(r * std::cos(t), r * std::sin(t), 0) + radius * Eigen::Vector3d(u(rng), u(rng), 0.3 * u(rng));
      const Eigen::Vector3d x1 = x0 + 2.5 * Eigen::Vector3d(u(rng), u(rng), 0.2 * u(rng));
      int none = -1;
      const bool full = d.segment_within(x0, x1, radius, none);
      const int i0 = static_cast<int>(std::lround(t / (2 * M_PI) * n)) % n;  // the segment near x0
      for (const int hint : {i0, (i0 + 3) % n, (i0 + 20) % n, (i0 + n - 31) % n, (i0 + 300) % n, 0}) {
        int h = hint;
        EXPECT_EQ(d.segment_within(x0, x1, radius, h), full) << "segment " << k << ", hint " << hint;
      }
      // Against 400 samples (off by at most 1/800 of the length, under 0.01 mm).
      double sampled = 0;
      for (int j = 0; j <= 400; ++j)
        sampled = std::max(sampled, test::distance_to_polyline(x0 + (j / 400.0) * (x1 - x0), P, true));
      if (std::abs(sampled - radius) > 1e-2) {
        EXPECT_EQ(full, sampled < radius) << "segment " << k << " deviation " << sampled;
        (sampled < radius ? inside : outside) += 1;
      }
    }
    EXPECT_GT(inside, 20) << radius;
    EXPECT_GT(outside, 20) << radius;
  }
}

TEST(PolylineDistance, ASegmentAlongThePolylineIsSettledExactly) {
  // A smoothed curve lies against its envelope: segments parallel to the initial polyline at nearly the
  // full distance. Bounding by the Lipschitz constant alone halves such a segment down to the tolerance
  // (1e10 pieces for 10 mm at 1e-9); the per-segment convexity bound settles it at once.
  MatrixX3d P(11, 3);
  for (int i = 0; i <= 10; ++i) P.row(i) << i, 0, 0;
  const PolylineDistance d(P, false);
  EXPECT_NEAR(d.segment_deviation({0, 1, 0}, {10, 1, 0}, 1e-9), 1.0, 1e-9);
  EXPECT_NEAR(d.segment_deviation({0.5, 0.3, 0.4}, {9.5, 0.3, 0.4}, 1e-9), 0.5, 1e-9);
  // Beyond the end the distance grows; the farthest point is the far end.
  EXPECT_NEAR(d.segment_deviation({5, 1, 0}, {12, 1, 0}, 1e-9), std::sqrt(5.0), 1e-9);
  // A bend: along the chord across a 90-degree corner the nearest segment changes in the middle,
  // where the distance peaks (sqrt(2) / 2 times the offset of the chord from the corner).
  MatrixX3d C(3, 3);
  C << 10, 0, 0, 0, 0, 0, 0, 10, 0;
  const PolylineDistance dc(C, false);
  EXPECT_NEAR(dc.segment_deviation({4, 0, 0}, {0, 4, 0}, 1e-9), 2.0, 1e-8);
  EXPECT_NEAR(dc.segment_deviation({4, 0.5, 0}, {0.5, 4, 0}, 1e-9), 2.25, 1e-8);
}

}  // namespace
}  // namespace unfurl
