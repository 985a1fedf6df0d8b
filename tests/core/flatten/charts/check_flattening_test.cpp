// The self-check of a result (check_flattening.h): each problem it names is made on purpose here and
// found, with its piece and count; results that are right pass with no problem. Then the failures
// the issue found by hand (the shoe last relaxed by the paper's rule, pole fans, a collapsed grid)
// are found on the real methods' results.
#include "core/flatten/charts/check_flattening.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/grid/last_regions.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl {
namespace {

// A flat strip of n x 1 quads in the plane z = 0, 10 mm by 1 mm per quad, its UV the identity (mm).
TriMesh strip(int n) {
  TriMesh m;
  m.V.resize(2 * (n + 1), 3);
  for (int i = 0; i <= n; ++i) {
    m.V.row(2 * i) << 10.0 * i, 0, 0;
    m.V.row(2 * i + 1) << 10.0 * i, 1, 0;
  }
  m.F.resize(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    m.F.row(2 * i) << 2 * i, 2 * i + 2, 2 * i + 1;
    m.F.row(2 * i + 1) << 2 * i + 1, 2 * i + 2, 2 * i + 3;
  }
  m.UV = m.V.leftCols(2);
  m.FUV = m.F;
  return m;
}

std::vector<Problem::Kind> kinds(const std::vector<Problem>& ps) {
  std::vector<Problem::Kind> k;
  for (const Problem& p : ps) k.push_back(p.kind);
  return k;
}

const Problem* find_kind(const std::vector<Problem>& ps, Problem::Kind k) {
  for (const Problem& p : ps)
    if (p.kind == k) return &p;
  return nullptr;
}

TEST(CheckFlattening, AnIsometricStripPasses) {
  EXPECT_TRUE(check_flattening(single_chart_flattening("test", strip(8), true)).empty());
}

TEST(CheckFlattening, AnEmptyResultIsAProblem) {
  const std::vector<Problem> p = check_flattening(Flattening{});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].kind, Problem::Kind::Empty);
  EXPECT_STREQ(problem_kind_name(p[0].kind), "empty");
}

TEST(CheckFlattening, OneFlippedTriangleIsCountedInItsPiece) {
  TriMesh m = strip(8);
  // Corner 3 of the strip pushed across the opposite side of its triangles: triangle 3 turns over.
  m.UV.row(3) << 0, -1;  // vertex 3 = (10, 1): its triangles 1 (1,2,3) and 2 (2,4,3) flip
  const std::vector<Problem> p = check_flattening(single_chart_flattening("test", m, true));
  const Problem* f = find_kind(p, Problem::Kind::Flipped);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->piece, 0);
  EXPECT_EQ(f->count, 2);
  EXPECT_EQ(f->text(), "piece 0: 2 flipped triangles");
}

TEST(CheckFlattening, AMirroredPieceIsNamedAsSuch) {
  TriMesh m = strip(4);
  m.UV.col(0) *= -1;
  const std::vector<Problem> p = check_flattening(single_chart_flattening("test", m, true));
  const Problem* f = find_kind(p, Problem::Kind::Flipped);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->count, 8);
  EXPECT_NE(f->what.find("mirrored"), std::string::npos);
}

TEST(CheckFlattening, CollapsedAndNonFiniteCoordinatesAreProblems) {
  TriMesh line = strip(4);
  line.UV.col(1).setZero();  // the strip collapsed onto a line: every triangle degenerate
  std::vector<Problem> p = check_flattening(single_chart_flattening("test", line, true));
  const Problem* d = find_kind(p, Problem::Kind::Degenerate);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->count, 8);
  EXPECT_EQ(find_kind(p, Problem::Kind::Flipped), nullptr);
  // Also for a method without a physical scale (the area ratio is then the result's own).
  EXPECT_NE(find_kind(check_flattening(single_chart_flattening("test", line, false)), Problem::Kind::Degenerate),
            nullptr);
  // ...but a uniformly scaled result of such a method is fine.
  TriMesh scaled = strip(4);
  scaled.UV *= 1e-6;  // flat area 1e-12 of the surface's
  EXPECT_TRUE(check_flattening(single_chart_flattening("test", scaled, false)).empty());
  EXPECT_FALSE(check_flattening(single_chart_flattening("test", scaled, true)).empty()) << "in mm it is collapsed";

  TriMesh nan = strip(4);
  nan.UV(5, 0) = std::nan("");
  p = check_flattening(single_chart_flattening("test", nan, true));
  const Problem* n = find_kind(p, Problem::Kind::NonFinite);
  ASSERT_NE(n, nullptr);
  EXPECT_EQ(n->count, 1);
}

TEST(CheckFlattening, AStripWoundPastAFullTurnOverlapsItselfWithoutAFlip) {
  // 40 quads along a circular arc of 1.3 turns: each triangle keeps its orientation, but the strip
  // runs over its own beginning.
  const int n = 40;
  TriMesh m = strip(n);
  const double turn = 1.3 * 2 * std::numbers::pi;
  for (int i = 0; i <= n; ++i) {
    const double a = turn * i / n;
    for (int s = 0; s < 2; ++s) {
      const double r = 50.0 - s;  // outer side first, so the triangles stay counter-clockwise
      m.UV.row(2 * i + s) << r * std::sin(a), -r * std::cos(a);
    }
  }
  const std::vector<Problem> p = check_flattening(single_chart_flattening("test", m, false));
  EXPECT_EQ(find_kind(p, Problem::Kind::Flipped), nullptr);
  const Problem* o = find_kind(p, Problem::Kind::SelfOverlap);
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->piece, 0);
  EXPECT_GT(o->count, 0);
  // The same strip bent through three quarters of a turn does not.
  for (int i = 0; i <= n; ++i) {
    const double a = 0.75 * 2 * std::numbers::pi * i / n;
    for (int s = 0; s < 2; ++s) m.UV.row(2 * i + s) << (50.0 - s) * std::sin(a), -(50.0 - s) * std::cos(a);
  }
  EXPECT_TRUE(check_flattening(single_chart_flattening("test", m, false)).empty());
}

// Two charts of the strip, the second placed at `offset`.
Flattening two_strips(const Eigen::Vector2d& offset, int n2 = 8, double scale2 = 1) {
  std::vector<Chart> charts;
  const TriMesh a = strip(8);
  for (int k = 0; k < 2; ++k) {
    Chart c;
    c.mesh = k == 0 ? a : strip(n2);
    if (k == 1) c.mesh.UV *= scale2;
    c.source_vertex.resize(static_cast<size_t>(c.mesh.num_vertices()));
    for (int v = 0; v < c.mesh.num_vertices(); ++v) c.source_vertex[static_cast<size_t>(v)] = v + k * a.num_vertices();
    if (k == 1) c.placement.translation = offset;
    charts.push_back(std::move(c));
  }
  MatrixX3d V(charts[0].mesh.V.rows() + charts[1].mesh.V.rows(), 3);
  V << charts[0].mesh.V, charts[1].mesh.V;
  return assemble_flattening("test", V, std::move(charts), scale2 == 1);
}

TEST(CheckFlattening, PiecesThatCrossOrContainEachOtherInTheLayoutOverlap) {
  EXPECT_TRUE(check_flattening(two_strips({0, 5})).empty()) << "apart";
  std::vector<Problem> p = check_flattening(two_strips({5, 0.5}));
  const Problem* o = find_kind(p, Problem::Kind::Overlap);
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->piece, 0);
  EXPECT_NE(o->what.find("piece 1"), std::string::npos);
  // A small piece lying wholly inside a larger one: no outline crossing, still an overlap.
  p = check_flattening(two_strips({20.5, 0.25}, 1, 0.05));
  o = find_kind(p, Problem::Kind::Overlap);
  ASSERT_NE(o, nullptr);
  EXPECT_NE(o->what.find("inside"), std::string::npos);
}

// n x n unit squares (two triangles each, UV = xy, mm) laid on a 2 mm lattice, and a 0.25 mm square
// inside each of the squares listed in `hosts`, appended as the last charts.
Flattening square_lattice(int n, const std::vector<int>& hosts) {
  std::vector<Chart> charts;
  std::vector<Eigen::Vector3d> corners;
  auto add = [&](const Eigen::Vector2d& at, double side) {
    Chart c;
    c.mesh.V.resize(4, 3);
    c.mesh.V << 0, 0, 0, side, 0, 0, side, side, 0, 0, side, 0;
    c.mesh.F.resize(2, 3);
    c.mesh.F << 0, 1, 2, 0, 2, 3;
    c.mesh.UV = c.mesh.V.leftCols(2);
    c.mesh.FUV = c.mesh.F;
    c.placement.translation = at;
    for (int v = 0; v < 4; ++v) {
      c.source_vertex.push_back(static_cast<int>(corners.size()));
      corners.push_back(c.mesh.V.row(v).transpose() + Eigen::Vector3d(at.x(), at.y(), 0));
    }
    charts.push_back(std::move(c));
  };
  for (int k = 0; k < n * n; ++k) add(Eigen::Vector2d(2.0 * (k % n), 2.0 * (k / n)), 1);
  for (int h : hosts) add(Eigen::Vector2d(2.0 * (h % n) + 0.5, 2.0 * (h / n) + 0.5), 0.25);
  MatrixX3d V(static_cast<Eigen::Index>(corners.size()), 3);
  for (size_t i = 0; i < corners.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = corners[i].transpose();
  return assemble_flattening("test", V, std::move(charts), true);
}

TEST(CheckFlattening, AmongThousandsOfPiecesExactlyTheContainedOnesOverlap) {
  // 60 x 60 pieces apart: no problem (touching lattice boxes are not overlaps either).
  EXPECT_TRUE(check_flattening(square_lattice(60, {})).empty());
  // Small pieces inside pieces 17, 1234 and 3599 (the last, at the far corner): each host, and only
  // it, overlaps its guest, which lies inside it.
  const std::vector<int> hosts = {17, 1234, 3599};
  const std::vector<Problem> p = check_flattening(square_lattice(60, hosts));
  ASSERT_EQ(p.size(), hosts.size());
  for (size_t i = 0; i < hosts.size(); ++i) {
    EXPECT_EQ(p[i].kind, Problem::Kind::Overlap);
    EXPECT_EQ(p[i].piece, hosts[i]);
    EXPECT_EQ(p[i].what, "overlaps piece " + std::to_string(3600 + static_cast<int>(i)) +
                             " in the layout (one lies inside the other)");
  }
}

TEST(CheckFlattening, FiguresOfTheMethodBecomeProblems) {
  Flattening f = single_chart_flattening("test", strip(4), true);
  f.charts[0].figures.converged = false;
  f.charts[0].figures.iterations = 100;
  EXPECT_EQ(kinds(check_flattening(f)), std::vector<Problem::Kind>{Problem::Kind::NotConverged});
  f.charts[0].figures.diverged = true;
  EXPECT_EQ(kinds(check_flattening(f)), std::vector<Problem::Kind>{Problem::Kind::Diverged});
  f.charts[0].figures = {};
  f.charts[0].figures.over_threshold = true;
  EXPECT_EQ(kinds(check_flattening(f)), std::vector<Problem::Kind>{Problem::Kind::OverThreshold});
}

// --match-seams' outcome of a piece: a partly matched or kept piece is a seams_unmatched problem that
// says how far its seams miss; a matched one is none.
TEST(CheckFlattening, APieceWhoseSeamsMatchSeamsCouldNotMatchIsAProblem) {
  Flattening f = single_chart_flattening("test", strip(4), true);
  ChartFigures& fig = f.charts[0].figures;
  fig.seam_match = ChartFigures::SeamMatch::Matched;
  fig.seam_match_step = 1;
  EXPECT_TRUE(check_flattening(f).empty());
  fig.seam_match = ChartFigures::SeamMatch::Partial;
  fig.seam_match_step = 0.25;
  fig.seam_mismatch_mm = 1.5;
  fig.seam_mismatch_rel = 0.02;
  std::vector<Problem> p = check_flattening(f);
  ASSERT_EQ(kinds(p), std::vector<Problem::Kind>{Problem::Kind::SeamsUnmatched});
  EXPECT_STREQ(problem_kind_name(p[0].kind), "seams_unmatched");
  EXPECT_EQ(p[0].piece, 0);
  EXPECT_NE(p[0].what.find("25%"), std::string::npos) << p[0].what;
  EXPECT_NE(p[0].what.find("1.5 mm (2%"), std::string::npos) << p[0].what;
  fig.seam_match = ChartFigures::SeamMatch::Kept;
  EXPECT_EQ(kinds(check_flattening(f)), std::vector<Problem::Kind>{Problem::Kind::SeamsUnmatched});
}

// The failures found by hand, on the methods' real results.
TEST(CheckFlattening, ThePapersCentroidRuleOnTheShoeLastIsFoundOutAndTheDefaultIsClean) {
  const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), 81, 41);
  FlattenOptions paper;
  paper.relax.relaxation = RelaxOptions::Relaxation::Centroid;
  paper.relax.max_iterations = 100;
  const std::vector<Problem> bad = check_flattening(flatten_last_regions(g, "relax", paper));
  EXPECT_NE(find_kind(bad, Problem::Kind::Diverged), nullptr);
  EXPECT_NE(find_kind(bad, Problem::Kind::Flipped), nullptr);
  const std::vector<Problem> good = check_flattening(flatten_last_regions(g, "relax"));
  for (const Problem& p : good) ADD_FAILURE() << p.text();
}

TEST(CheckFlattening, PoleFansDoNotFoldInAnyMethod) {
  // Rows collapsed onto a pole are one flat point per piece (grid methods) and one vertex (mesh
  // methods); left apart, their fans folded over themselves at the tips.
  for (const char* surface : {"hemisphere", "sphere", "shoe-last"}) {
    const auto [nu, nv] = builtin_default_grid(surface);
    const SampledGrid g = sample_grid(*make_builtin_surface(surface), nu, nv);
    for (const char* method : {"geodesic", "relax", "lscm", "arap"}) {
      for (const Problem& p : check_flattening(flatten_grid(g, method)))
        if (p.kind == Problem::Kind::SelfOverlap || p.kind == Problem::Kind::Flipped)
          ADD_FAILURE() << surface << " " << method << ": " << p.text();
    }
  }
}

TEST(CheckFlattening, AGridTooCoarseToDevelopIsReportedNotHidden) {
  // 3 x 3 samples of a cone: each piece's one strip is above the threshold and the relaxation
  // collapses it; the summary must not print a conformal distortion of 0 for it either.
  const SampledGrid g = sample_grid(*make_builtin_surface("cone"), 3, 3);
  const Flattening f = flatten_grid(g, "relax");
  const std::vector<Problem> p = check_flattening(f);
  EXPECT_FALSE(p.empty());
  const DistortionSummary s = summarize_distortion(assembled_mesh(f));
  if (s.degenerate == s.triangles) {
    EXPECT_TRUE(std::isnan(s.conformal.mean)) << "no value outside [1, inf)";
  } else {
    EXPECT_GE(s.conformal.mean, 1.0);
  }
}

}  // namespace
}  // namespace unfurl
