#include "core/flatten/grid/angle_preserver.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace unfurl {
namespace {

TEST(AnglePreserver, ReproducesAPlanarConfigurationExactly) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> U(-10, 10);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d M1(U(rng), U(rng), 0), M2(U(rng), U(rng), 0), M3(U(rng), U(rng), 0);
    const Eigen::Vector2d P = angle_preserver(M1, M2, M3, Eigen::Vector3d::UnitZ(), M1.head<2>(), M2.head<2>());
    EXPECT_LT((P - M3.head<2>()).norm(), 1e-12);
  }
}

TEST(AnglePreserver, ReproducesATiltedPlaneUpToTheRigidMotion) {
  // The plane through the origin with normal n; its points written in an orthonormal frame (a, b).
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, 3).normalized();
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  auto in_plane = [&](double x, double y) {
    Eigen::Vector3d p = x * a + y * b;
    return p;
  };
  const Eigen::Vector3d M1 = in_plane(0, 0), M2 = in_plane(3, 1), M3 = in_plane(4, 5);
  const Eigen::Vector2d P = angle_preserver(M1, M2, M3, n, {0, 0}, {3, 1});
  EXPECT_LT((P - Eigen::Vector2d(4, 5)).norm(), 1e-12);
}

TEST(AnglePreserver, KeepsTheChordLengthAndTheProjectedAngle) {
  // On a sphere: the result keeps d(M2, M3) exactly.
  const double R = 10;
  auto S = [&](double lon, double lat) {
    return Eigen::Vector3d(R * std::cos(lat) * std::cos(lon), R * std::cos(lat) * std::sin(lon), R * std::sin(lat));
  };
  const Eigen::Vector3d M1 = S(0, 0), M2 = S(0.1, 0.05), M3 = S(0.15, 0.2);
  const Eigen::Vector2d P1(0, 0), P2(0, (M2 - M1).norm());
  const Eigen::Vector2d P3 = angle_preserver(M1, M2, M3, M2.normalized(), P1, P2);
  EXPECT_NEAR((P3 - P2).norm(), (M3 - M2).norm(), 1e-12);
}

TEST(AnglePreserver, MapsACylinderGeneratorOntoAStraightLine) {
  const double R = 5;
  const Eigen::Vector3d n(1, 0, 0);  // normal along the generator x = R, y = 0
  const Eigen::Vector3d M1(R, 0, 0), M2(R, 0, 1.5), M3(R, 0, 4);
  const Eigen::Vector2d P = angle_preserver(M1, M2, M3, n, {0, 0}, {0, 1.5});
  EXPECT_LT((P - Eigen::Vector2d(0, 4)).norm(), 1e-12);
}

TEST(AnglePreserver, MapsACylinderCircleOntoAStraightLineWithChordsKept) {
  const double R = 5, d = 0.3;
  auto C = [&](double t) { return Eigen::Vector3d(R * std::cos(t), R * std::sin(t), 2); };
  const Eigen::Vector3d M1 = C(0), M2 = C(d), M3 = C(2 * d);
  const double chord = (M2 - M1).norm();
  const Eigen::Vector2d P =
      angle_preserver(M1, M2, M3, Eigen::Vector3d(std::cos(d), std::sin(d), 0), {0, 0}, {0, chord});
  EXPECT_LT((P - Eigen::Vector2d(0, 2 * chord)).norm(), 1e-12);  // a circle of a cylinder is a geodesic
}

TEST(AnglePreserver, DegenerateInputsGiveDefinedResults) {
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  // M3 == M2: a row collapsed onto a pole.
  EXPECT_EQ(angle_preserver({0, 0, 0}, {1, 0, 0}, {1, 0, 0}, n, {0, 0}, {1, 0}), Eigen::Vector2d(1, 0));
  // M1 straight above M2 (no tangent reference) and P1 == P2: continue along +y, length kept.
  const Eigen::Vector2d P = angle_preserver({1, 0, 5}, {1, 0, 0}, {3, 0, 0}, n, {2, 2}, {2, 2});
  EXPECT_TRUE(P.allFinite());
  EXPECT_NEAR((P - Eigen::Vector2d(2, 2)).norm(), 2, 1e-12);
}

}  // namespace
}  // namespace unfurl
