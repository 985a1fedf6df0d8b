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
