#include "core/pattern/nest_pieces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/charts/place_charts.h"
#include "core/pattern/allowance_layout.h"
#include "core/pattern/clipper_paths.h"
#include "core/pattern/grain_line.h"
#include "core/pattern/pattern.h"
#include "pattern_fixtures.h"

namespace unfurl {
namespace {

// Nests `f` and checks it the slow way: pairwise polygon intersection of the placed cut lines, every
// piece inside the sheet's width, every grain line along the sheet (+y or -y), the figures.
void expect_good_nesting(const Flattening& f, const NestOptions& o) {
  const NestResult r = nest_pieces(f, o);
  EXPECT_EQ(r.overlapping_pairs, 0);
  const Flattening placed = place_charts(f, r.placements);
  const Pattern p = make_pattern(placed, {.allowance_mm = o.allowance_mm});
  EXPECT_TRUE(p.overlapping_cuts.empty());
  double used = 0;
  for (size_t k = 0; k < p.pieces.size(); ++k) {
    const Eigen::Vector2d g = grain_direction(placed.charts[k], o.grain_deg);
    EXPECT_NEAR(std::abs(g.y()), 1.0, 1e-9) << "piece " << k << " grain " << g.transpose();
    for (const MatrixX2d& C : p.pieces[k].cut) {
      EXPECT_GE(C.col(0).minCoeff(), o.spacing_mm / 2 - 1e-6);
      EXPECT_LE(C.col(0).maxCoeff(), o.sheet_width_mm - o.spacing_mm / 2 + 1e-6);
      EXPECT_GE(C.col(1).minCoeff(), o.spacing_mm / 2 - 1e-6);
      EXPECT_LE(C.col(1).maxCoeff(), r.sheet_length_mm - o.spacing_mm / 2 + 1e-6);
    }
    used += p.pieces[k].cut_area;
    for (size_t j = k + 1; j < p.pieces.size(); ++j)
      EXPECT_EQ(intersection_area(p.pieces[k].cut, p.pieces[j].cut), 0.0) << k << " and " << j;
  }
  EXPECT_NEAR(r.used_percent / (100 * used / (o.sheet_width_mm * r.sheet_length_mm)), 1.0, 1e-6);  // Clipper's 10 nm grid
  EXPECT_GT(r.used_percent, 20.0);
  EXPECT_LE(r.used_percent, 100.0);
  for (const Problem& q : check_flattening(placed)) EXPECT_NE(q.kind, Problem::Kind::Overlap) << q.text();
}

TEST(NestPieces, LaysTheShoeLastOnASheetWithoutOverlapGrainAlongTheSheet) {
  expect_good_nesting(test::shoe_last_regions(), {.sheet_width_mm = 500, .spacing_mm = 5, .allowance_mm = 6});
}

TEST(NestPieces, LaysTheSpheresPiecesOnANarrowSheetWithoutOverlap) {
  const Flattening f = test::sphere_pieces();
  ASSERT_GE(f.charts.size(), 2u);
  expect_good_nesting(f, {.sheet_width_mm = 400, .spacing_mm = 3});
  expect_good_nesting(f, {.sheet_width_mm = 400, .spacing_mm = 3, .grain_deg = 30.0});
}

TEST(AllowanceLayout, GivesTheSpheresCutLinesRoomWhereTheirOwnLayoutLetsThemOverlap) {
  const Flattening f = test::sphere_pieces();
  EXPECT_FALSE(make_pattern(f, {.allowance_mm = 5}).overlapping_cuts.empty());  // the check can fail
  const Pattern p = make_pattern(place_charts(f, allowance_layout(f, 5)), {.allowance_mm = 5});
  EXPECT_TRUE(p.overlapping_cuts.empty());
}

TEST(NestPieces, AWiderSheetIsNoLonger) {
  const Flattening f = test::shoe_last_regions();
  const double narrow = nest_pieces(f, {.sheet_width_mm = 350}).sheet_length_mm;
  const double wide = nest_pieces(f, {.sheet_width_mm = 1200}).sheet_length_mm;
  EXPECT_LE(wide, narrow);
}

TEST(NestPieces, RefusesASheetNarrowerThanAPiece) {
  const Flattening f = test::shoe_last_regions();
  try {
    nest_pieces(f, {.sheet_width_mm = 20});
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("more than the sheet's 20.0 mm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace unfurl
