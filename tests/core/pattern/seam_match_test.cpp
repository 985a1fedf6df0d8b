// The seams of --match-seams (core/flatten/charts/match_seams.h) as a pattern maker measures them:
// the goals of issue 15 on the sphere's pieces, the shoe last's three and automatic mesh pieces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/analysis/distortion.h"
#include "core/flatten/charts/auto_pieces.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/charts/match_seams.h"
#include "core/flatten/grid/last_regions.h"
#include "core/flatten/registry.h"
#include "core/io/mesh_file.h"
#include "core/pattern/pattern.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

FlattenOptions matched() {
  FlattenOptions o;
  o.seams.match = true;
  return o;
}

// Every seam of `f`'s pattern: both flat lengths within 0.2 mm of each other and within 0.5% of the
// 3D length; the notches of both sides at equal flat arc lengths within 0.2 mm.
void expect_seams_sewable(const Flattening& f, const std::string& label) {
  const Pattern p = make_pattern(f, {.notch_spacing_mm = 20});
  ASSERT_FALSE(p.seams.empty()) << label;
  for (size_t s = 0; s < p.seams.size(); ++s) {
    const PatternSeam& seam = p.seams[s];
    const double a = seam.side[0].flat_length, b = seam.side[1].flat_length, l = seam.length_3d;
    EXPECT_LE(std::abs(a - b), 0.2) << label << " seam " << s << ": " << a << " and " << b << " mm";
    EXPECT_LE(std::abs(a / l - 1), 0.005) << label << " seam " << s << ": " << a << " mm, 3D " << l << " mm";
    EXPECT_LE(std::abs(b / l - 1), 0.005) << label << " seam " << s << ": " << b << " mm, 3D " << l << " mm";
    const SeamNotches& n = p.notches[s];
    ASSERT_EQ(n.arc[0].size(), n.arc[1].size());
    for (size_t k = 0; k < n.arc[0].size(); ++k)
      EXPECT_LE(std::abs(n.arc[0][k] - n.arc[1][k]), 0.2) << label << " seam " << s << " notch " << k;
  }
}

// No flipped, degenerate or overlapping piece.
void expect_unfolded(const Flattening& f, const std::string& label) {
  for (const Problem& q : check_flattening(f))
    EXPECT_FALSE(q.kind == Problem::Kind::Flipped || q.kind == Problem::Kind::Degenerate ||
                 q.kind == Problem::Kind::SelfOverlap || q.kind == Problem::Kind::Overlap)
        << label << ": " << q.text();
}

// Area, angle (conformal) and isometric distortion, mean and max, at most 10% above the method's own.
void expect_distortion_within_10_percent(const SeamMatchReport& r, const std::string& label) {
  const std::pair<const char*, MeanMax SeamFigures::*> measures[] = {
      {"area", &SeamFigures::area}, {"conformal", &SeamFigures::conformal}, {"isometric", &SeamFigures::isometric}};
  for (const auto& [name, m] : measures) {
    EXPECT_LE((r.after.*m).mean, 1.1 * (r.before.*m).mean) << label << " " << name << " mean";
    EXPECT_LE((r.after.*m).max, 1.1 * (r.before.*m).max) << label << " " << name << " max";
  }
}

// The sphere's automatic pieces (geodesic, 33 x 33: six pieces, two of them caps at the poles).
TEST(MatchSeams, SpherePiecesMeetTheGoals) {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 33, 33);
  const Flattening f = flatten_grid(g, "geodesic", matched());
  ASSERT_EQ(f.num_pieces, 6);
  ASSERT_TRUE(f.seam_match.has_value());
  EXPECT_TRUE(f.seam_match->kept.empty());
  expect_seams_sewable(f, "sphere");
  expect_unfolded(f, "sphere");
  expect_distortion_within_10_percent(*f.seam_match, "sphere");
}

// The sphere in four pieces, as the issue asks: its default grid with the curve threshold 0.1 on both
// sides (`unfurl flatten --surface sphere --threshold 0.1`), by both piece methods.
TEST(MatchSeams, SphereInFourPiecesMeetsTheGoals) {
  const auto [nu, nv] = builtin_default_grid("sphere");
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), nu, nv);
  for (const char* method : {"geodesic", "relax"}) {
    FlattenOptions o = matched();
    o.pieces.grow.threshold_left = o.pieces.grow.threshold_right = 0.1;
    const Flattening f = flatten_grid(g, method, o);
    ASSERT_EQ(f.num_pieces, 4) << method;
    ASSERT_TRUE(f.seam_match.has_value());
    EXPECT_TRUE(f.seam_match->kept.empty()) << method;
    expect_seams_sewable(f, std::string("sphere in 4, ") + method);
    expect_unfolded(f, std::string("sphere in 4, ") + method);
    expect_distortion_within_10_percent(*f.seam_match, std::string("sphere in 4, ") + method);
  }
}

TEST(MatchSeams, ShoeLastThreePiecesMeetTheGoals) {
  const auto [nu, nv] = builtin_default_grid("shoe-last");
  const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), nu, nv);
  const Flattening f = flatten_last_regions(g, "relax", matched());
  ASSERT_EQ(f.num_pieces, 3);
  ASSERT_TRUE(f.seam_match.has_value());
  EXPECT_TRUE(f.seam_match->kept.empty());
  expect_seams_sewable(f, "shoe last");
  expect_unfolded(f, "shoe last");
  expect_distortion_within_10_percent(*f.seam_match, "shoe last");
}

TEST(MatchSeams, AutomaticPiecesOfAClosedCgalMeshStayUnfoldedWithSewableSeams) {
  const TriMesh m = read_mesh(test::cgal_mesh_dir() + "/blob-closed.off");
  const Flattening f = flatten_mesh(m, "arap", matched());
  ASSERT_GE(f.num_pieces, 2);
  ASSERT_TRUE(f.seam_match.has_value());
  expect_seams_sewable(f, "blob-closed");
  expect_unfolded(f, "blob-closed");
}

// A piece that the local/global re-solve folds (the elephant's automatic ARAP pieces: piece 5, whose
// matched seams pull a thin part across itself) is never returned folded: it goes on from the largest
// fold-free share of that re-solve with the flip-free re-solve, and says how far its seams are from
// their matched lengths; a piece that misses the goal is a seams_unmatched problem, and only then.
TEST(MatchSeams, APieceThatFoldsWhenMatchedIsReturnedUnfoldedWithItsSeamsReported) {
  const TriMesh m = read_mesh(test::cgal_mesh_dir() + "/elephant.off");
  const Flattening f = flatten_mesh(m, "arap", matched());
  ASSERT_TRUE(f.seam_match.has_value());
  const SeamMatchReport& r = *f.seam_match;
  ASSERT_FALSE(r.fold_free.empty());  // the case this test is for
  expect_unfolded(f, "elephant");
  const std::vector<Problem> problems = check_flattening(f);
  const SeamMatchOptions goal;
  for (size_t k = 0; k < f.charts.size(); ++k) {
    const ChartFigures& c = f.charts[k].figures;
    const bool unmatched =
        c.seam_match == ChartFigures::SeamMatch::Partial || c.seam_match == ChartFigures::SeamMatch::Kept;
    const bool reported = std::any_of(problems.begin(), problems.end(), [&](const Problem& q) {
      return q.kind == Problem::Kind::SeamsUnmatched && q.piece == static_cast<int>(k);
    });
    EXPECT_EQ(unmatched, reported) << "piece " << k;
    if (c.seam_match == ChartFigures::SeamMatch::Matched) {
      EXPECT_LE(c.seam_mismatch_mm, goal.goal_mm) << "piece " << k;
      EXPECT_LE(c.seam_mismatch_rel, goal.goal_rel) << "piece " << k;
    } else if (unmatched) {
      EXPECT_TRUE(c.seam_mismatch_mm > goal.goal_mm || c.seam_mismatch_rel > goal.goal_rel) << "piece " << k;
    }
  }
  for (const int k : r.fold_free) {
    const ChartFigures& c = f.charts[static_cast<size_t>(k)].figures;
    EXPECT_GT(c.seam_match_step, 0.0) << "piece " << k;
    EXPECT_LT(c.seam_match_step, 1.0) << "piece " << k;
  }
  // Only a piece that folds when matched misses the goal (elephant: piece 5, 25% of its re-solve).
  EXPECT_TRUE(r.kept.empty());
  for (const int k : r.partial) EXPECT_NE(std::find(r.fold_free.begin(), r.fold_free.end(), k), r.fold_free.end()) << k;
  // Every seam between two matched pieces sews: both sides within 0.2 mm of each other and 0.5% of 3D.
  const Pattern p = make_pattern(f, {});
  int sewn = 0;
  for (const PatternSeam& seam : p.seams) {
    const auto outcome = [&](int side) {
      return f.charts[static_cast<size_t>(seam.side[side].piece)].figures.seam_match;
    };
    if (outcome(0) != ChartFigures::SeamMatch::Matched || outcome(1) != ChartFigures::SeamMatch::Matched) continue;
    const double a = seam.side[0].flat_length, b = seam.side[1].flat_length, l = seam.length_3d;
    EXPECT_LE(std::abs(a - b), 0.2) << a << " and " << b << " mm";
    EXPECT_LE(std::abs(a / l - 1), 0.005) << a << " mm, 3D " << l << " mm";
    EXPECT_LE(std::abs(b / l - 1), 0.005) << b << " mm, 3D " << l << " mm";
    ++sewn;
  }
  EXPECT_GT(sewn, 10);
}

// --pieces auto cuts pieces under --max-distortion (1.04 by default); matching the seams moves
// distortion into them (blob-closed: the whole result's mean isometric 1.033 -> 1.046), so pieces can
// end above it. Each is named (seam_match.over_max_distortion, its matched_distortion) and reported
// as an over_threshold problem; every other matched piece is at or under the threshold.
TEST(MatchSeams, MatchedAutomaticPiecesAboveMaxDistortionAreReportedAsProblems) {
  const TriMesh m = read_mesh(test::cgal_mesh_dir() + "/blob-closed.off");
  const Flattening f = flatten_mesh(m, "arap", matched());
  ASSERT_TRUE(f.seam_match.has_value());
  const std::vector<int>& over = f.seam_match->over_max_distortion;
  EXPECT_FALSE(over.empty());  // the case this test is for
  const std::vector<Problem> problems = check_flattening(f);
  for (size_t k = 0; k < f.charts.size(); ++k) {
    const Chart& c = f.charts[k];
    EXPECT_EQ(c.figures.max_distortion, AutoPiecesOptions{}.max_distortion);
    const double mean = summarize_distortion(c.mesh).isometric.mean;
    const bool listed = std::find(over.begin(), over.end(), static_cast<int>(k)) != over.end();
    const bool reported = std::any_of(problems.begin(), problems.end(), [&](const Problem& q) {
      return q.kind == Problem::Kind::OverThreshold && q.piece == static_cast<int>(k);
    });
    EXPECT_EQ(listed, reported) << "piece " << k;
    if (listed) {
      EXPECT_NEAR(c.figures.matched_distortion, mean, 1e-12) << "piece " << k;
      EXPECT_GT(mean, c.figures.max_distortion) << "piece " << k;
    } else {
      EXPECT_EQ(c.figures.matched_distortion, 0.0) << "piece " << k;
      EXPECT_LE(mean, c.figures.max_distortion) << "piece " << k;
    }
  }
  // Before matching every piece was under the threshold: nothing to report.
  for (const Problem& q : check_flattening(flatten_mesh(m, "arap")))
    EXPECT_NE(q.kind, Problem::Kind::OverThreshold) << q.text();
}

}  // namespace
}  // namespace unfurl
