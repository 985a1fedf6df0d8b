#include "core/pattern/seam_allowance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/pattern/pattern.h"
#include "pattern_fixtures.h"

namespace unfurl {
namespace {

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}
double boundary_distance(const Eigen::Vector2d& p, const MatrixX2d& P) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    best = std::min(best, segment_distance(p, P.row(i).transpose(), P.row((i + 1) % P.rows()).transpose()));
  return best;
}
OutlineLoop loop_of(std::initializer_list<std::pair<double, double>> pts) {
  OutlineLoop L;
  L.P.resize(static_cast<Eigen::Index>(pts.size()), 2);
  Eigen::Index i = 0;
  for (auto [x, y] : pts) L.P.row(i++) << x, y;
  return L;
}
double area(const MatrixX2d& P) {
  double a = 0;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Index j = (i + 1) % P.rows();
    a += 0.5 * (P(i, 0) * P(j, 1) - P(j, 0) * P(i, 1));
  }
  return a;
}

// Distances from points sampled every 0.5 mm along the cut line to the sewing line: never below the
// width, at most the miter limit times it, and exactly the width along the straight runs.
struct Sampled {
  double min = std::numeric_limits<double>::infinity(), max = 0;
  double share_at_width = 0;
};
Sampled sample(const std::vector<MatrixX2d>& cut, const MatrixX2d& outline, double w) {
  Sampled s;
  int n = 0, at = 0;
  for (const MatrixX2d& C : cut)
    for (Eigen::Index i = 0; i < C.rows(); ++i) {
      const Eigen::Vector2d a = C.row(i), b = C.row((i + 1) % C.rows());
      const int steps = std::max(1, static_cast<int>((b - a).norm() / 0.5));
      for (int k = 0; k < steps; ++k) {
        const double d = boundary_distance(a + (b - a) * (k / static_cast<double>(steps)), outline);
        s.min = std::min(s.min, d);
        s.max = std::max(s.max, d);
        at += std::abs(d - w) < 1e-3;
        ++n;
      }
    }
  s.share_at_width = static_cast<double>(at) / n;
  return s;
}

TEST(SeamAllowance, OfASquareIsTheSquareGrownByTheWidthWithSharpCorners) {
  const OutlineLoop sq = loop_of({{0, 0}, {100, 0}, {100, 100}, {0, 100}});
  const std::vector<MatrixX2d> cut = seam_allowance({sq}, {.width_mm = 10});
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_NEAR(area(cut[0]), 120.0 * 120.0, 1e-3);  // mitred: the corners are square, not rounded
  const Sampled s = sample(cut, sq.P, 10);
  EXPECT_NEAR(s.min, 10.0, 1e-3);
  EXPECT_NEAR(s.max, 10.0 * std::sqrt(2.0), 1e-3);  // the corner point
}

TEST(SeamAllowance, OfAConcaveShapeIsAtTheWidthEverywhereAndItsSharpTipIsBounded) {
  // an L with a reflex corner and a 10-degree spike: unbounded, the spike's mitre would reach
  // 5 / sin(5 deg) = 57 mm out
  const double reach = 40 / std::tan(5.0 * M_PI / 180.0);  // the spike's tip: 5 degrees off either side
  const OutlineLoop L = loop_of({{0, 0}, {80, 0}, {80, 30}, {30, 30}, {30, 80}, {0, 80}, {-reach, 40}});
  const double w = 5;
  const std::vector<MatrixX2d> cut = seam_allowance({L}, {.width_mm = w, .miter_limit = 2});
  const Sampled s = sample(cut, L.P, w);
  EXPECT_GT(s.min, w - 1e-3);
  EXPECT_LT(s.max, 2 * w + 1e-3);
  EXPECT_GT(s.share_at_width, 0.95);
}

TEST(SeamAllowance, OnTheShoeLastsPiecesIsAtTheWidthEverywhere) {
  const Pattern p = make_pattern(test::shoe_last_regions(), {.allowance_mm = 8});
  for (const PatternPiece& piece : p.pieces) {
    ASSERT_EQ(piece.outline.size(), 1u) << piece.name;
    const Sampled s = sample(piece.cut, piece.outline[0].P, 8);
    EXPECT_GT(s.min, 8 - 1e-3) << piece.name;
    EXPECT_LT(s.max, 16 + 1e-3) << piece.name;
    EXPECT_GT(s.share_at_width, 0.9) << piece.name;
    EXPECT_GT(piece.cut_area, piece.flat_area + 8 * piece.outline[0].perimeter() * 0.95) << piece.name;
  }
}

TEST(SeamAllowance, RefusesANegativeWidth) {
  const OutlineLoop sq = loop_of({{0, 0}, {1, 0}, {1, 1}});
  EXPECT_THROW(seam_allowance({sq}, {.width_mm = -1}), InvalidInput);
  EXPECT_THROW(seam_allowance({sq}, {.width_mm = 1, .miter_limit = 0.5}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
