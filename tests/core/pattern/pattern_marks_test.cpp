// What the viewer draws and checks of a pattern: its marks as segments (pattern_marks.h), the seams
// over the matching goal (seam_tolerance.h), and the pattern's own layout (pattern_layout.h).
#include "core/pattern/pattern_marks.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/flatten/charts/place_charts.h"
#include "core/pattern/allowance_layout.h"
#include "core/pattern/pattern_file.h"
#include "core/pattern/pattern_layout.h"
#include "core/pattern/pattern_svg.h"
#include "core/pattern/seam_tolerance.h"
#include "pattern_fixtures.h"

namespace unfurl {
namespace {

// `svg` without the numbers of cairo's surface ids (id="surface1", "surface2", ...: they count the
// surfaces made by the process).
std::string without_surface_ids(std::string svg) {
  const std::string key = "id=\"surface";
  for (size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
    size_t end = at + key.size();
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    svg.erase(at + key.size(), end - at - key.size());
  }
  return svg;
}

TEST(PatternMarks, AreTheGrainLinesNotchesAndCutLinesOfThePattern) {
  const Pattern p = make_pattern(test::two_piece_plane(), {.allowance_mm = 4, .notch_spacing_mm = 20});
  const PatternMarks m = pattern_marks(p);
  // Grain: the line and two strokes per arrow head, 5 mm back along it and 2 mm aside.
  ASSERT_EQ(m.grain.size(), 5 * p.pieces.size());
  for (size_t k = 0; k < p.pieces.size(); ++k) {
    const PatternPiece& q = p.pieces[k];
    EXPECT_EQ(m.grain[5 * k][0], q.grain_from);
    EXPECT_EQ(m.grain[5 * k][1], q.grain_to);
    const Eigen::Vector2d d = (q.grain_to - q.grain_from).normalized();
    for (int s = 1; s < 5; ++s) {
      const Eigen::Vector2d stroke = m.grain[5 * k + s][1] - m.grain[5 * k + s][0];
      EXPECT_NEAR(stroke.norm(), std::sqrt(29.0), 1e-9);
      EXPECT_NEAR(std::abs(stroke.dot(d)), 5.0, 1e-9);
    }
  }
  // Notches: one per notch of each side, across the allowance and 3 mm into the piece.
  size_t notches = 0;
  for (const SeamNotches& n : p.notches) notches += n.at[0].size() + n.at[1].size();
  ASSERT_GT(notches, 4u);
  ASSERT_EQ(m.notches.size(), notches);
  size_t i = 0;
  for (const SeamNotches& n : p.notches)
    for (int side = 0; side < 2; ++side)
      for (size_t q = 0; q < n.at[side].size(); ++q, ++i) {
        EXPECT_NEAR((m.notches[i][0] - (n.at[side][q] - 4 * n.inward[side][q])).norm(), 0, 1e-12);
        EXPECT_NEAR((m.notches[i][1] - m.notches[i][0]).norm(), 7.0, 1e-9);
      }
  // Cut lines: every side of every cut polygon, 4 mm outside the sewing line.
  size_t sides = 0;
  for (const PatternPiece& q : p.pieces)
    for (const MatrixX2d& C : q.cut) sides += static_cast<size_t>(C.rows());
  EXPECT_EQ(m.cut.size(), sides);
  EXPECT_TRUE(pattern_marks(make_pattern(test::two_piece_plane())).cut.empty());  // no allowance, no cut line
}

TEST(SeamTolerance, FlagsSidesApartOrOffTheSurfaceLength) {
  const Pattern good = make_pattern(test::two_piece_plane());
  ASSERT_EQ(good.seams.size(), 1u);
  EXPECT_NEAR(good.seams[0].length_3d, 60.0, 1e-9);
  EXPECT_FALSE(seam_over_tolerance(good.seams[0]));
  // The right piece 1% taller: 60.6 mm against 60, 0.6 mm apart.
  const Pattern off = make_pattern(test::two_piece_plane(1.01));
  EXPECT_TRUE(seam_over_tolerance(off.seams[0]));
  EXPECT_FALSE(seam_over_tolerance(off.seams[0], {.difference_mm = 0.7, .percent_3d = 1.1}));
  EXPECT_TRUE(seam_over_tolerance(off.seams[0], {.difference_mm = 0.7, .percent_3d = 0.9}));  // 1% off the surface
  // 0.003 of 60 mm: 0.18 mm apart, 0.3% off: within the goal.
  EXPECT_FALSE(seam_over_tolerance(make_pattern(test::two_piece_plane(1.003)).seams[0]));
}

TEST(PatternLayout, NestsOrMakesRoomForTheAllowanceElseKeepsTheLayout) {
  const Flattening f = test::sphere_pieces();
  const PatternLayout own = pattern_layout(f);
  EXPECT_FALSE(own.nest);
  for (size_t k = 0; k < f.charts.size(); ++k) {
    EXPECT_EQ(own.flat.charts[k].placement.translation, f.charts[k].placement.translation);
    EXPECT_EQ(own.flat.charts[k].placement.rotation, f.charts[k].placement.rotation);
  }
  const PatternLayout room = pattern_layout(f, {.allowance_mm = 5});
  EXPECT_FALSE(room.nest);
  const std::vector<ChartPlacement> expect = allowance_layout(f, 5);
  for (size_t k = 0; k < f.charts.size(); ++k)
    EXPECT_EQ(room.flat.charts[k].placement.translation, expect[k].translation);
  EXPECT_TRUE(make_pattern(room.flat, {.allowance_mm = 5}).overlapping_cuts.empty());
  const PatternLayout nested = pattern_layout(f, {.allowance_mm = 5, .sheet_width_mm = 400.0, .spacing_mm = 3});
  ASSERT_TRUE(nested.nest);
  EXPECT_EQ(nested.nest->overlapping_pairs, 0);
  const NestResult direct = nest_pieces(f, {.sheet_width_mm = 400, .spacing_mm = 3, .allowance_mm = 5});
  for (size_t k = 0; k < f.charts.size(); ++k)
    EXPECT_EQ(nested.flat.charts[k].placement.translation, direct.placements[k].translation);
  // The file writers by extension: the SVG of pattern_svg (cairo numbers its surfaces through the
  // process: "surface1", "surface2", ...), any other extension refused.
  const Pattern p = make_pattern(room.flat, {.allowance_mm = 5});
  EXPECT_EQ(without_surface_ids(pattern_file_bytes(p, "a.SVG")), without_surface_ids(pattern_svg(p)));
  EXPECT_THROW(pattern_file_bytes(p, "a.png"), InvalidInput);
}

}  // namespace
}  // namespace unfurl
