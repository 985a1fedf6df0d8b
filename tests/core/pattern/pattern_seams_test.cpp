#include "core/pattern/pattern_seams.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/pattern/pattern.h"
#include "core/pattern/piece_outline.h"
#include "core/pattern/seam_notches.h"
#include "pattern_fixtures.h"

namespace unfurl {
namespace {

std::vector<std::vector<OutlineLoop>> outlines_of(const Flattening& f) {
  std::vector<std::vector<OutlineLoop>> o;
  for (const Chart& c : f.charts) o.push_back(piece_outline(c));
  return o;
}

TEST(PieceOutline, IsTheChartsBoundaryCounterClockwiseAtItsPlacement) {
  const Flattening f = test::two_piece_plane();
  const std::vector<OutlineLoop> a = piece_outline(f.charts[0]), b = piece_outline(f.charts[1]);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(a[0].signed_area(), 50.0 * 60.0, 1e-9);
  EXPECT_NEAR(b[0].signed_area(), 50.0 * 60.0, 1e-9);  // turned by 90 degrees: still counter-clockwise
  EXPECT_NEAR(a[0].perimeter(), 220.0, 1e-9);
  EXPECT_EQ(a[0].P.rows(), 3 + 4 + 3 + 4);  // the boundary vertices of a 4 x 5 grid
  EXPECT_NEAR(chart_flat_area(f.charts[1]), 3000.0, 1e-9);
  // chart 1 is placed turned by 90 degrees at (200, 10): its own (0, 0) lies at (200, 10)
  const Eigen::AlignedBox2d box(b[0].P.colwise().minCoeff().transpose(), b[0].P.colwise().maxCoeff().transpose());
  EXPECT_NEAR(box.min().x(), 200 - 60, 1e-9);
  EXPECT_NEAR(box.max().y(), 10 + 50, 1e-9);
}

TEST(PatternSeams, FindsTheCutBetweenTwoPiecesWithBothFlatLengthsAndTheSurfaceLength) {
  const Flattening f = test::two_piece_plane(1.1);  // the right piece stretched along the seam by 10%
  const auto o = outlines_of(f);
  const std::vector<PatternSeam> seams = pattern_seams(o);
  ASSERT_EQ(seams.size(), 1u);
  const PatternSeam& s = seams[0];
  EXPECT_NE(s.side[0].piece, s.side[1].piece);
  EXPECT_FALSE(s.closed);
  ASSERT_EQ(s.side[0].points.size(), 5u);  // the seam's 5 vertices x = 50, y = 0 7 22 41 60
  EXPECT_NEAR(s.length_3d, 60.0, 1e-9);
  EXPECT_NEAR(s.side[s.side[0].piece == 0 ? 0 : 1].flat_length, 60.0, 1e-9);
  EXPECT_NEAR(s.side[s.side[0].piece == 0 ? 1 : 0].flat_length, 66.0, 1e-9);
  for (size_t k = 0; k < s.side[0].points.size(); ++k)  // point k of both sides: one surface vertex
    EXPECT_EQ(o[static_cast<size_t>(s.side[0].piece)][0].source[static_cast<size_t>(s.side[0].points[k])],
              o[static_cast<size_t>(s.side[1].piece)][0].source[static_cast<size_t>(s.side[1].points[k])]);
}

TEST(SeamNotches, SitAtEqualArcLengthsOnBothSidesAndAtTheSeamsEnds) {
  const Flattening f = test::two_piece_plane();
  const auto o = outlines_of(f);
  const std::vector<PatternSeam> seams = pattern_seams(o);
  ASSERT_EQ(seams.size(), 1u);
  const SeamNotches n = seam_notches(seams[0], o, 10.0);  // 60 mm: 7 notches, 10 mm apart
  ASSERT_EQ(n.arc[0].size(), 7u);
  ASSERT_EQ(n.arc[1].size(), 7u);
  for (size_t k = 0; k < 7; ++k) {
    EXPECT_NEAR(n.arc[0][k], 10.0 * static_cast<double>(k), 1e-9);
    EXPECT_NEAR(n.arc[1][k], n.arc[0][k], 1e-9);
  }
  // notch k of both sides is one point of the surface: back in each chart's own frame, x = 50
  for (int side = 0; side < 2; ++side) {
    const Chart& c = f.charts[static_cast<size_t>(seams[0].side[side].piece)];
    const Eigen::Rotation2Dd R(c.placement.rotation);
    for (size_t k = 0; k < 7; ++k) {
      const Eigen::Vector2d own = R.inverse() * (n.at[side][k] - c.placement.translation);
      const double x = own.x() + (seams[0].side[side].piece == 1 ? 50 : 0);
      EXPECT_NEAR(x, 50.0, 1e-9);
      EXPECT_NEAR(own.y(), n.arc_3d[k], 1e-9) << "side " << side << " notch " << k;
      // the inward normal points into the piece: into x < 50 on the left piece, x > 50 on the right
      const Eigen::Vector2d in_own = R.inverse() * n.inward[side][k];
      EXPECT_NEAR(in_own.x(), seams[0].side[side].piece == 0 ? -1.0 : 1.0, 1e-9);
    }
  }
}

TEST(SeamNotches, MatchByTheSurfaceWhereTheFlatSidesDiffer) {
  const Flattening f = test::two_piece_plane(1.1);
  const auto o = outlines_of(f);
  const std::vector<PatternSeam> seams = pattern_seams(o);
  const SeamNotches n = seam_notches(seams[0], o, 25.0);  // round(60 / 25) = 2 steps: 0, 30, 60
  const int left = seams[0].side[0].piece == 0 ? 0 : 1;
  ASSERT_EQ(n.arc[0].size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(n.arc_3d[k], 30.0 * static_cast<double>(k), 1e-9);
    EXPECT_NEAR(n.arc[left][k], 30.0 * static_cast<double>(k), 1e-9);
    EXPECT_NEAR(n.arc[1 - left][k], 33.0 * static_cast<double>(k), 1e-9);
  }
}

TEST(PatternSeams, OnTheShoeLastJoinTheSoleToBothSidesAtTheirSurfaceLength) {
  const Flattening f = test::shoe_last_regions();
  const Pattern p = make_pattern(f);
  ASSERT_EQ(p.pieces.size(), 3u);
  EXPECT_EQ(p.pieces[0].name, "sole");
  EXPECT_EQ(p.pieces[1].name, "interior");
  EXPECT_EQ(p.pieces[2].name, "exterior");
  int sole_seams = 0;
  for (const PatternSeam& s : p.seams) {
    const bool sole = s.side[0].piece == 0 || s.side[1].piece == 0;
    sole_seams += sole;
    EXPECT_GT(s.length_3d, 100.0);
    for (int side = 0; side < 2; ++side)  // a developed seam is not longer than ~10% off its surface length
      EXPECT_NEAR(s.side[side].flat_length / s.length_3d, 1.0, 0.1);
    // notches: the same count on both sides, ends included, arc lengths increasing to the side's length
    const SeamNotches& n = p.notches[static_cast<size_t>(&s - p.seams.data())];
    ASSERT_EQ(n.arc[0].size(), n.arc[1].size());
    ASSERT_GE(n.arc[0].size(), 2u);
    for (int side = 0; side < 2; ++side) {
      EXPECT_NEAR(n.arc[side].front(), 0.0, 1e-9);
      if (!s.closed) {
        EXPECT_NEAR(n.arc[side].back(), s.side[side].flat_length, 1e-6);
      }
      for (size_t k = 1; k < n.arc[side].size(); ++k) EXPECT_GT(n.arc[side][k], n.arc[side][k - 1]);
    }
  }
  EXPECT_EQ(sole_seams, 2);  // the sole meets the interior and the exterior side
}

}  // namespace
}  // namespace unfurl
