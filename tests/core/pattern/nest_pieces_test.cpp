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
#include "core/pattern/piece_outline.h"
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
// (x, y, 0)): A, a 100 mm square with a V notch down to (30, 50) in its top, and B, 95 mm tall, whose
// V-shaped bottom is A's notch mirrored (its point at x = 70). On a sheet just wider than them with
// the grain along their own y, B mirrored drops into A's notch; as it is, or turned by 180 degrees,
// it cannot.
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

TEST(NestPieces, WithoutMirrorPiecesNoPieceIsMirrored) {
  for (const Flattening& f : {notch_pair(), test::shoe_last_regions(), test::sphere_pieces()}) {
    const NestResult r = nest_pieces(f, {.sheet_width_mm = 500, .spacing_mm = 0, .grain_deg = 90.0});
    for (const ChartPlacement& at : r.placements) EXPECT_FALSE(at.mirror);
  }
  // The notch pair: B's point stands on A's right slope at x = 70, 50 + 40 * 50 / 70 = 78.6 mm up.
  const NestResult r = nest_pieces(notch_pair(), {.sheet_width_mm = 102, .spacing_mm = 0, .grain_deg = 90.0});
  // (The skyline's 1 mm columns on edges of slope up to 5/3 put a piece up to about 3.4 mm higher.)
  EXPECT_NEAR(r.sheet_length_mm, 50 + 50 * 40.0 / 70 + 95, 3.5);
}

TEST(NestPieces, MirrorsAPieceWhereThatSavesLengthWithoutOverlapGrainAlongTheSheet) {
  const NestOptions o{.sheet_width_mm = 102, .spacing_mm = 0, .grain_deg = 90.0, .allow_mirror = true};
  const Flattening f = notch_pair();
  const NestResult r = nest_pieces(f, o);
  ASSERT_EQ(r.placements.size(), 2u);
  EXPECT_FALSE(r.placements[0].mirror);
  EXPECT_TRUE(r.placements[1].mirror);         // B, mirrored, drops into A's notch
  EXPECT_NEAR(r.sheet_length_mm, 145.0, 3.5);  // its point in A's notch, 50 mm up, plus its 95
  EXPECT_LT(r.sheet_length_mm, nest_pieces(f, {.sheet_width_mm = 102, .spacing_mm = 0, .grain_deg = 90.0}).sheet_length_mm - 20);
  expect_good_nesting(f, o);
  const Flattening placed = place_charts(f, r.placements);
  for (const Problem& q : check_flattening(placed)) ADD_FAILURE() << q.text();  // not "flipped"
  const Pattern p = make_pattern(placed);
  EXPECT_FALSE(p.pieces[0].mirrored);
  EXPECT_TRUE(p.pieces[1].mirrored);
  EXPECT_EQ(piece_label(p.pieces[0]), "piece 1");
  EXPECT_EQ(piece_label(p.pieces[1]), "piece 2 (mirrored)");
  EXPECT_EQ(p.pieces[1].name, "piece 2");
  EXPECT_NEAR(p.pieces[1].cut_area, 7000.0, 1e-3);  // drawn mirrored, its cut line counter-clockwise
  // The real pieces with mirroring allowed: apart, grain along the sheet, never longer than without.
  for (const auto& [g, o2] : {std::pair{test::shoe_last_regions(), NestOptions{.sheet_width_mm = 500, .spacing_mm = 5, .allowance_mm = 6, .allow_mirror = true}},
                              std::pair{test::sphere_pieces(), NestOptions{.sheet_width_mm = 400, .spacing_mm = 3, .grain_deg = 30.0, .allow_mirror = true}}}) {
    expect_good_nesting(g, o2);
    NestOptions plain = o2;
    plain.allow_mirror = false;
    EXPECT_LE(nest_pieces(g, o2).sheet_length_mm, nest_pieces(g, plain).sheet_length_mm);
  }
}

// A mirrored placement (p -> R M p + t, M = diag(-1, 1)): the piece's outline is the mirror image of
// its unmirrored outline point for point, still counter-clockwise with the piece's area, while the
// placed triangles themselves turn clockwise (negative signed areas).
TEST(NestPieces, AMirroredPiecesOutlineIsTheMirrorImageCounterClockwise) {
  Flattening f = notch_pair();
  Chart c = f.charts[1];
  c.placement = {};
  const std::vector<OutlineLoop> own = piece_outline(c);
  c.placement = {Eigen::Vector2d(300, 10), 0.0, true};
  const std::vector<OutlineLoop> mirrored = piece_outline(c);
  ASSERT_EQ(own.size(), 1u);
  ASSERT_EQ(mirrored.size(), 1u);
  EXPECT_NEAR(own[0].signed_area(), 7000.0, 1e-9);
  EXPECT_NEAR(mirrored[0].signed_area(), 7000.0, 1e-9);
  ASSERT_EQ(own[0].P.rows(), mirrored[0].P.rows());
  for (Eigen::Index i = 0; i < own[0].P.rows(); ++i) {  // the same surface points, mirrored
    Eigen::Index j = 0;
    while (j < own[0].P.rows() && own[0].source[static_cast<size_t>(j)] != mirrored[0].source[static_cast<size_t>(i)]) ++j;
    ASSERT_LT(j, own[0].P.rows());
    EXPECT_NEAR(mirrored[0].P(i, 0), 300 - own[0].P(j, 0), 1e-12);
    EXPECT_NEAR(mirrored[0].P(i, 1), 10 + own[0].P(j, 1), 1e-12);
  }
  const MatrixX2d uv = c.placement.apply(c.mesh.UV);
  for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t) {
    const Eigen::Vector2d a = uv.row(c.mesh.FUV(t, 0)), b = uv.row(c.mesh.FUV(t, 1)), d = uv.row(c.mesh.FUV(t, 2));
    const Eigen::Vector2d e = b - a, g = d - a;
    EXPECT_LT(e.x() * g.y() - e.y() * g.x(), 0.0) << t;
  }
  EXPECT_NEAR(chart_flat_area(c), 7000.0, 1e-9);
}

}  // namespace
}  // namespace unfurl
