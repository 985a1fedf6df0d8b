#include "core/curves/stretch_fixpoint.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/curves/curve_meshes.h"
#include "core/curves/curve_turning.h"
#include "core/curves/isoline_curves.h"

namespace unfurl {
namespace {

// `count` consecutive points of the isoline phi = level of `mesh`, starting at its point `first`.
std::vector<SurfacePoint> isoline_stretch(const TriMesh& mesh, const Eigen::VectorXd& phi, double level, size_t first, size_t count) {
  const SurfaceCurveSet set = isoline_curves(mesh, phi, {level}, "phi");
  EXPECT_FALSE(set.curves.empty());
  if (set.curves.empty()) return {};
  const std::vector<SurfacePoint>& P = set.curves[0].points;
  EXPECT_GE(P.size(), first + count);
  if (P.size() < first + count) return {};
  return std::vector<SurfacePoint>(P.begin() + static_cast<long>(first), P.begin() + static_cast<long>(first + count));
}

// Moves the inner points along their edges by a seeded zigzag of up to `amount` of the edge, kept in [0.05, 0.95].
void zigzag(std::vector<SurfacePoint>& s, double amount) {
  for (size_t i = 1; i + 1 < s.size(); ++i)
    if (s[i].kind == SurfacePoint::Kind::Edge) s[i].t = std::clamp(s[i].t + (i % 2 ? amount : -amount), 0.05, 0.95);
}

TEST(StretchFixpoint, OnAPlaneTheStretchBecomesTheStraightSegmentBetweenItsEnds) {
  const TriMesh m = test::jittered_plane(20, 20.0, 0.3, 5);
  const MeshGraph g = mesh_graph(m);
  Eigen::VectorXd phi = m.V.col(1) - 0.37 * m.V.col(0);
  std::vector<SurfacePoint> s = isoline_stretch(m, phi, 4.1, 3, 14);
  ASSERT_EQ(s.size(), 14u);
  for (const SurfacePoint& p : s) ASSERT_EQ(p.kind, SurfacePoint::Kind::Edge);
  zigzag(s, 0.3);
  const std::optional<std::vector<double>> t = stretch_fixpoint(g, s, 0, {});
  ASSERT_TRUE(t.has_value());
  ASSERT_EQ(t->size(), s.size() - 2);
  const Eigen::Vector3d a = position(m, s.front()), u = (position(m, s.back()) - a).normalized();
  double off = 0;
  for (size_t i = 1; i + 1 < s.size(); ++i) {
    SurfacePoint p = s[i];
    p.t = (*t)[i - 1];
    EXPECT_GE(p.t, 0.0);
    EXPECT_LE(p.t, 1.0);
    const Eigen::Vector3d d = position(m, p) - a;
    off = std::max(off, (d - d.dot(u) * u).norm());
  }
  // Off the straight line by rounding only (the zigzag moved the points up to 0.3 of an edge, ~0.3 mm).
  EXPECT_LT(off, 1e-9);
}

TEST(StretchFixpoint, OnASphereEveryInnerPointIsLeftWithoutTurning) {
  const TriMesh m = test::icosphere(4, 10);
  const MeshGraph g = mesh_graph(m);
  std::vector<SurfacePoint> s = isoline_stretch(m, m.V.col(2), 0.7, 0, 9);
  ASSERT_EQ(s.size(), 9u);
  const double before = turning_at(g, s[3], s[4], s[5]);
  zigzag(s, 0.2);
  const std::optional<std::vector<double>> t = stretch_fixpoint(g, s, 0, {});
  ASSERT_TRUE(t.has_value());
  std::vector<SurfacePoint> r = s;
  for (size_t i = 1; i + 1 < r.size(); ++i) {
    r[i].t = (*t)[i - 1];
    ASSERT_GT(r[i].t, 0.0);  // the geodesic stays inside the strip of faces
    ASSERT_LT(r[i].t, 1.0);
  }
  // The small circle z = 0.7 turns; the straightened stretch is a geodesic of the faces it crosses.
  EXPECT_GT(before, 1e-3);
  for (size_t i = 1; i + 1 < r.size(); ++i) EXPECT_LT(turning_at(g, r[i - 1], r[i], r[i + 1]), 1e-9) << "point " << i;
}

// The parameter where the chord a-c crosses the line of b's edge, in the plane z = 0.
double chord_crossing(const TriMesh& m, const SurfacePoint& a, const SurfacePoint& b, const SurfacePoint& c) {
  const Eigen::Vector2d A = position(m, a).head<2>(), C = position(m, c).head<2>();
  const Eigen::Vector2d P0 = m.V.row(b.v0).head<2>().transpose(), E = m.V.row(b.v1).head<2>().transpose() - P0;
  const Eigen::Vector2d D = C - A;
  const auto cross = [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x.x() * y.y() - x.y() * y.x(); };
  return cross(A - P0, D) / cross(E, D);
}

TEST(StretchFixpoint, WithABalanceEachPointSitsAtItsS1Target) {
  const TriMesh m = test::jittered_plane(20, 20.0, 0.3, 11);
  const MeshGraph g = mesh_graph(m);
  Eigen::VectorXd phi = m.V.col(1) + 0.21 * m.V.col(0);
  std::vector<SurfacePoint> s = isoline_stretch(m, phi, 9.3, 2, 12);
  ASSERT_EQ(s.size(), 12u);
  std::vector<double> ta;
  for (size_t i = 1; i + 1 < s.size(); ++i) ta.push_back(s[i].t);  // the isoline as the initial curve
  zigzag(s, 0.25);
  const double beta = 0.6;
  const std::optional<std::vector<double>> t = stretch_fixpoint(g, s, beta, ta);
  ASSERT_TRUE(t.has_value());
  std::vector<SurfacePoint> r = s;
  for (size_t i = 1; i + 1 < r.size(); ++i) r[i].t = (*t)[i - 1];
  double worst = 0, moved = 0;
  for (size_t i = 1; i + 1 < r.size(); ++i) {
    const double target = (1 - beta) * chord_crossing(m, r[i - 1], r[i], r[i + 1]) + beta * ta[i - 1];
    worst = std::max(worst, std::abs(target - r[i].t));
    moved = std::max(moved, std::abs(r[i].t - s[i].t));
  }
  EXPECT_GT(moved, 0.05);   // the zigzag was undone
  EXPECT_LT(worst, 1e-10);  // the fixed point of step S1 (the iteration stops at changes under 1e-12)
}

TEST(StretchFixpoint, RefusesPointsThatShareNoFace) {
  const TriMesh m = test::jittered_plane(20, 20.0, 0.3, 5);
  const MeshGraph g = mesh_graph(m);
  std::vector<SurfacePoint> s = isoline_stretch(m, m.V.col(1) - 0.37 * m.V.col(0), 4.1, 3, 8);
  ASSERT_EQ(s.size(), 8u);
  EXPECT_TRUE(stretch_fixpoint(g, s, 0, {}).has_value());
  std::swap(s[3], s[5]);
  EXPECT_FALSE(stretch_fixpoint(g, s, 0, {}).has_value());
  EXPECT_FALSE(stretch_fixpoint(g, std::vector<SurfacePoint>(s.begin(), s.begin() + 2), 0, {}).has_value());
}

}  // namespace
}  // namespace unfurl
