#include "core/pattern/nest_pieces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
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

// Two flat polygons, each fanned from its vertex `apex` into triangles, as two charts (UV = xy, 3D =
// (x, y, 0)): A, a square with a V notch at x = 30 in its top, and B, whose V-shaped bottom is A's
// notch mirrored (its point at x = 70), 95 mm tall. Laid on a sheet just wider than them with the
// grain along their own y, B mirrored fits into A's notch; turned by 180 degrees or as it is, it
// does not.
Flattening notch_pair() {
  const std::vector<std::vector<Eigen::Vector2d>> polys = {
      {{0, 0}, {100, 0}, {100, 100}, {30, 50}, {0, 100}}, {{0, 50}, {70, 0}, {100, 50}, {100, 95}, {0, 95}}};
  const int apex[] = {3, 1};
  MatrixX3d V(10, 3);
  std::vector<Chart> charts(2);
  for (int k = 0; k < 2; ++k) {
    Chart& c = charts[static_cast<size_t>(k)];
    const auto& P = polys[static_cast<size_t>(k)];
    c.mesh.V.resize(5, 3);
    c.mesh.UV.resize(5, 2);
    for (int i = 0; i < 5; ++i) {
      c.mesh.UV.row(i) = P[static_cast<size_t>(i)].transpose();
      c.mesh.V.row(i) << P[static_cast<size_t>(i)].x(), P[static_cast<size_t>(i)].y(), 0;
      V.row(5 * k + i) = c.mesh.V.row(i);
      c.source_vertex.push_back(5 * k + i);
    }
    c.mesh.F.resize(3, 3);
    for (int t = 0; t < 3; ++t) c.mesh.F.row(t) << apex[k], (apex[k] + 1 + t) % 5, (apex[k] + 2 + t) % 5;
    c.mesh.FUV = c.mesh.F;
    c.figures.method = "test";
    c.id = static_cast<std::uint64_t>(k + 1);
  }
  return assemble_flattening("test", V, std::move(charts), true);
}

TEST(NestPieces, WithoutAllowMirrorNoPieceIsMirrored) {
  for (const Flattening& f : {notch_pair(), test::shoe_last_regions(), test::sphere_pieces()}) {
    const NestResult r = nest_pieces(f, {.sheet_width_mm = 500, .spacing_mm = 1, .grain_deg = 90.0});
    for (const ChartPlacement& at : r.placements) EXPECT_FALSE(at.mirror);
  }
  // The notch pair: B stands on A's notch points, 78.6 mm up (A's notch at x = 70 against B's point).
  // 1 mm apart, 0.5 mm to the sheet's ends; the skyline's 1 mm columns on edges of slope up to 5/3
  // put a piece up to about 3.4 mm higher.
  const NestResult r = nest_pieces(notch_pair(), {.sheet_width_mm = 102, .spacing_mm = 1, .grain_deg = 90.0});
  EXPECT_NEAR(r.sheet_length_mm, 50 + 50 * 40.0 / 70 + 95 + 1.5, 3.5);
}

TEST(NestPieces, AMirroredNestNeverOverlapsAndKeepsTheGrain) {
  const NestOptions o{.sheet_width_mm = 102, .spacing_mm = 1, .grain_deg = 90.0, .allow_mirror = true};
  const Flattening f = notch_pair();
  const NestResult r = nest_pieces(f, o);
  ASSERT_EQ(r.placements.size(), 2u);
  EXPECT_FALSE(r.placements[0].mirror);
  EXPECT_TRUE(r.placements[1].mirror);        // B, mirrored, drops into A's notch
  EXPECT_NEAR(r.sheet_length_mm, 50 + 95 + 1.5, 3.5);  // its point in A's notch, 50 mm up, plus its 95
  EXPECT_LT(r.sheet_length_mm, nest_pieces(f, {.sheet_width_mm = 102, .spacing_mm = 1, .grain_deg = 90.0}).sheet_length_mm - 20);
  expect_good_nesting(f, o);
  const Flattening placed = place_charts(f, r.placements);
  for (const Problem& q : check_flattening(placed)) ADD_FAILURE() << q.text();  // no "flipped" piece
  const Pattern p = make_pattern(placed);
  EXPECT_EQ(p.pieces[0].name, "piece 1");
  EXPECT_EQ(p.pieces[1].name, "piece 2 (mirrored)");
  EXPECT_NEAR(p.pieces[1].cut_area, p.pieces[1].flat_area, 1e-6);  // drawn mirrored, counter-clockwise
  // The real pieces, mirrored where that packs better: apart, grain along the sheet.
  expect_good_nesting(test::shoe_last_regions(), {.sheet_width_mm = 500, .spacing_mm = 5, .allowance_mm = 6, .allow_mirror = true});
  expect_good_nesting(test::sphere_pieces(), {.sheet_width_mm = 400, .spacing_mm = 3, .grain_deg = 30.0, .allow_mirror = true});
}

}  // namespace
}  // namespace unfurl
