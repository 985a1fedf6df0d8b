#include "core/flatten/grid/pieces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/revolution.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/shoe_last.h"

namespace unfurl {
namespace {

using Family = InitialCurve::Family;

const DevelopFn kGeodesic = [](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
  return develop_geodesic(g, c, m, o);
};

// Every quad of the grid (between valid corners) in exactly one piece.
void expect_partition(const SampledGrid& g, const std::vector<GridPiece>& pieces) {
  std::vector<int> owner(static_cast<size_t>((g.nu - 1) * (g.nv - 1)), -1);
  for (size_t k = 0; k < pieces.size(); ++k) {
    const IndexRect& r = pieces[k].rect;
    for (int i = r.i0 + 1; i <= r.i1; ++i)
      for (int j = r.j0 + 1; j <= r.j1; ++j) {
        int& o = owner[static_cast<size_t>((i - 1) * (g.nv - 1) + (j - 1))];
        EXPECT_EQ(o, -1) << "quad " << i << "," << j << " in pieces " << o << " and " << k;
        o = static_cast<int>(k);
      }
  }
  for (int o : owner) EXPECT_GE(o, 0);
}

TEST(Pieces, LowerThresholdNeverYieldsALargerPiece) {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 33, 17);
  int prev = 1 << 30;
  for (double T : {0.2, 0.1, 0.05, 0.02, 0.01, 0.005}) {
    const GridPiece p = develop_geodesic(g, {Family::U, 8, 0, -1}, QuadMask::all_free(33, 17), {T, T});
    const int size = p.rect.ni();
    EXPECT_LE(size, prev) << T;
    prev = size;
  }
}

TEST(Pieces, WholeSphereIsCoveredByPiecesUnderTheThreshold) {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 33, 17);
  for (AutoRule rule : {AutoRule::LeastGeodesicCurvature, AutoRule::LargestPiece}) {
    PiecesOptions o;
    o.grow = {0.03, 0.03};
    o.rule = rule;
    const std::vector<GridPiece> pieces = flatten_pieces(g, kGeodesic, o);
    EXPECT_GT(pieces.size(), 1u);
    expect_partition(g, pieces);
    for (const GridPiece& p : pieces) {
      if (!p.notes.empty()) continue;  // a forced minimum strip says so in its notes
      for (double m : p.curve_metric) EXPECT_LE(m, 0.03);
    }
    const Flattening f = grid_flattening(g, pieces, "geodesic");
    const TriMesh f_mesh = assembled_mesh(f);
    EXPECT_EQ(f_mesh.num_faces(), grid_triangle_count(33, 17) - 2 * 32);  // pole triangles dropped
    EXPECT_EQ(summarize_distortion(f_mesh).flipped, 0);
    EXPECT_TRUE(f_mesh.UV.allFinite());
  }
}

TEST(Pieces, EachTriangleCarriesTheErrorOfTheCurveClosingItsStrip) {
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), 33, 33);
  PiecesOptions o;
  o.curves = {{Family::U, 16, 0, -1}};
  o.auto_cover = false;
  o.grow = {1e9, 1e9};
  const DevelopFn revolution = [](const SampledGrid& gg, const InitialCurve& c, const QuadMask& m,
                                  const GrowOptions& go) { return develop_revolution(gg, c, m, go); };
  const std::vector<GridPiece> p = flatten_pieces(g, revolution, o);
  const Flattening f = grid_flattening(g, p, "revolution");
  ASSERT_EQ(f.curve_error.size(), assembled_mesh(f).num_faces());
  // Triangles next to the initial meridian carry the metric of its neighbour C_15. or C_17.;
  // the outermost strips carry those of C_0. and C_32., the largest.
  EXPECT_NEAR(f.curve_error.maxCoeff(), std::max(p[0].curve_metric.front(), p[0].curve_metric.back()), 1e-15);
  EXPECT_NEAR(f.curve_error.minCoeff(), std::min(p[0].curve_metric[15], p[0].curve_metric[17]), 1e-15);
  EXPECT_GT(f.curve_error.minCoeff(), 0);
}

TEST(Pieces, LayoutKeepsPieceBoundingBoxesApart) {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 33, 17);
  PiecesOptions o;
  o.grow = {0.02, 0.02};
  const std::vector<GridPiece> pieces = flatten_pieces(g, kGeodesic, o);
  const Flattening f = grid_flattening(g, pieces, "geodesic");
  ASSERT_EQ(f.charts.size(), pieces.size());
  std::vector<Eigen::Vector2d> off;
  for (size_t k = 0; k < pieces.size(); ++k) {
    // Each chart keeps its own frame (the piece's P), moved by its placement; grid points at one
    // pole share one flat point, the mean of theirs.
    const Chart& c = f.charts[k];
    std::vector<std::vector<int>> points_of_row(static_cast<size_t>(c.mesh.UV.rows()));
    for (int t = 0; t < c.mesh.num_faces(); ++t)
      for (int q = 0; q < 3; ++q) {
        std::vector<int>& v = points_of_row[static_cast<size_t>(c.mesh.FUV(t, q))];
        if (std::find(v.begin(), v.end(), c.mesh.F(t, q)) == v.end()) v.push_back(c.mesh.F(t, q));
      }
    for (Eigen::Index r = 0; r < c.mesh.UV.rows(); ++r) {
      const std::vector<int>& v = points_of_row[static_cast<size_t>(r)];
      if (v.empty()) continue;
      // The run of a pole: every grid point of the piece at that surface point.
      Eigen::RowVector2d mean = Eigen::RowVector2d::Zero();
      int run = 0;
      for (Eigen::Index l = 0; l < c.mesh.V.rows(); ++l)
        if (c.mesh.V.row(l) == c.mesh.V.row(v[0])) {
          mean += pieces[k].P.row(l);
          ++run;
        }
      mean /= run;
      if (v.size() == 1) {
        EXPECT_EQ(c.mesh.UV.row(r), pieces[k].P.row(v[0]));
      } else {
        for (int l : v) EXPECT_EQ(c.mesh.V.row(l), c.mesh.V.row(v[0])) << "only coincident points share a UV";
        EXPECT_NEAR((c.mesh.UV.row(r) - mean).norm(), 0, 1e-12);
      }
    }
    EXPECT_EQ(f.charts[k].placement.rotation, 0);
    off.push_back(f.charts[k].placement.translation);
  }
  for (size_t a = 0; a < pieces.size(); ++a)
    for (size_t b = a + 1; b < pieces.size(); ++b) {
      const Eigen::Vector2d la = pieces[a].P.colwise().minCoeff().transpose() + off[a];
      const Eigen::Vector2d ha = pieces[a].P.colwise().maxCoeff().transpose() + off[a];
      const Eigen::Vector2d lb = pieces[b].P.colwise().minCoeff().transpose() + off[b];
      const Eigen::Vector2d hb = pieces[b].P.colwise().maxCoeff().transpose() + off[b];
      const bool apart = ha.x() < lb.x() || hb.x() < la.x() || ha.y() < lb.y() || hb.y() < la.y();
      EXPECT_TRUE(apart) << a << " and " << b;
    }
}

TEST(Pieces, SeamVerticesAreSplitIntoOneTextureCoordinatePerPiece) {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 33, 17);
  PiecesOptions o;
  o.grow = {0.02, 0.02};
  const std::vector<GridPiece> pieces = flatten_pieces(g, kGeodesic, o);
  ASSERT_GE(pieces.size(), 2u);
  const Flattening f = grid_flattening(g, pieces, "geodesic");
  const TriMesh f_mesh = assembled_mesh(f);
  EXPECT_EQ(f.num_pieces, static_cast<int>(pieces.size()));
  // One texture coordinate per piece and grid point, the points of a pole (latitude +-90 deg: the
  // first and last grid column) once per piece.
  Eigen::Index uv = 0;
  for (const GridPiece& p : pieces)
    uv += p.P.rows() - (p.rect.j0 == 0 ? p.rect.ni() - 1 : 0) - (p.rect.j1 == g.nv - 1 ? p.rect.ni() - 1 : 0);
  EXPECT_EQ(f_mesh.UV.rows(), uv);
  EXPECT_EQ(f_mesh.num_vertices(), 32 * 15 + 2);  // positions welded: seam column and poles once
  // Along a seam, the two sides' texture coordinates of the same 3D vertex differ.
  std::vector<std::set<int>> uv_of_vertex(static_cast<size_t>(f_mesh.num_vertices()));
  for (int t = 0; t < f_mesh.num_faces(); ++t)
    for (int c = 0; c < 3; ++c) uv_of_vertex[static_cast<size_t>(f_mesh.F(t, c))].insert(f_mesh.FUV(t, c));
  int split = 0;
  for (const auto& s : uv_of_vertex) split += s.size() > 1;
  EXPECT_GT(split, 0);
}

TEST(Pieces, ExplicitCurveOutsideTheGridOrAlreadyFlattenedIsAnError) {
  const SampledGrid g = sample_grid(*make_builtin_surface("cone"), 9, 5);
  PiecesOptions o;
  o.auto_cover = false;
  o.curves = {{Family::U, 20, 0, -1}};
  EXPECT_THROW(flatten_pieces(g, kGeodesic, o), InvalidInput);
  o.curves = {{Family::V, 2, 3, 1}};
  EXPECT_THROW(flatten_pieces(g, kGeodesic, o), InvalidInput);
  o.grow = {1e9, 1e9};
  o.curves = {{Family::U, 4, 0, -1}, {Family::U, 5, 0, -1}};
  EXPECT_THROW(flatten_pieces(g, kGeodesic, o), InvalidInput);
}

TEST(Pieces, ShoeLastCutIntoSoleAndTwoSidesAsFigure14) {
  const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), 41, 41);
  std::vector<GridPiece> all;
  QuadMask used = QuadMask::all_free(41, 41);
  // The sole band |v| <= sole_v and the two sides, each flattened around its middle curve C_.j.
  int jlo = 0, jhi = 40;
  while (g.v[jlo + 1] <= -ShoeLast::sole_v) ++jlo;
  while (g.v[jhi - 1] >= ShoeLast::sole_v) --jhi;
  for (const IndexRect part : {IndexRect{0, 40, jlo, jhi}, IndexRect{0, 40, 0, jlo}, IndexRect{0, 40, jhi, 40}}) {
    PiecesOptions o;
    o.part = part;
    o.grow = {1e9, 1e9};
    o.auto_cover = false;
    o.curves = {{Family::V, (part.j0 + part.j1) / 2, 0, -1}};
    const std::vector<GridPiece> p = flatten_pieces(g, kGeodesic, o);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0].rect.j0, part.j0);
    EXPECT_EQ(p[0].rect.j1, part.j1);
    all.push_back(p[0]);
  }
  expect_partition(g, all);
  const Flattening f = grid_flattening(g, all, "geodesic");
  EXPECT_EQ(f.num_pieces, 3);
  EXPECT_TRUE(assembled_mesh(f).UV.allFinite());
}

// The report of each piece: the curve it grew around, its rectangle, the per-curve metric and, for
// relax, the dispersion of every iterate; the pieces' triangles add up to the mesh.
TEST(Pieces, FiguresOfEachPieceAreKeptInTheFlattening) {
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), 17, 17);
  FlattenOptions o;
  o.pieces.curves = {{Family::U, 8, 0, -1}};
  o.pieces.grow = {0.02, 0.02};
  for (const char* method : {"geodesic", "relax"}) {
    Flattening f = flatten_grid(g, method, o);
    measure_charts(f);
    ASSERT_EQ(f.charts.size(), static_cast<size_t>(f.num_pieces)) << method;
    int triangles = 0;
    for (size_t k = 0; k < f.charts.size(); ++k) {
      const ChartFigures& p = f.charts[k].figures;
      const int t = f.charts[k].mesh.num_faces();
      triangles += t;
      EXPECT_EQ(t, (f.piece.array() == static_cast<int>(k)).count()) << method << " piece " << k;
      EXPECT_EQ(p.distortion.triangles + p.distortion.degenerate, t) << method << " piece " << k;
      EXPECT_EQ(p.method, method);
      EXPECT_EQ(p.automatic, k > 0) << method << " piece " << k;
      const auto& curve = std::get<InitialCurve>(p.initial_curve);
      const int curves = curve.family == InitialCurve::Family::U ? p.i1 - p.i0 + 1 : p.j1 - p.j0 + 1;
      EXPECT_EQ(p.curve_metric.size(), static_cast<size_t>(curves)) << method;
      if (std::string(method) == "relax") {
        EXPECT_EQ(p.metric, "C(C_i.)");
        EXPECT_EQ(p.dispersion.size(), static_cast<size_t>(p.iterations) + 1);
        EXPECT_EQ(p.curve_dispersion.size(), p.curve_metric.size());
        EXPECT_GT(p.dispersion.front(), 0);
      } else {
        EXPECT_EQ(p.metric, "Cr");
        EXPECT_TRUE(p.dispersion.empty());
        EXPECT_TRUE(p.curve_dispersion.empty());
      }
    }
    EXPECT_EQ(triangles, assembled_mesh(f).num_faces()) << method;
    EXPECT_EQ(describe_chart_curve(f.charts[0].figures.initial_curve), "u=8:0-16");  // resolved to its whole range
    EXPECT_GT(f.num_pieces, 1) << method;  // 0.02 cannot hold the whole hemisphere
  }
}

TEST(Pieces, CurveMetricSummaryKeepsFiniteEntriesOnly) {
  const CurveMetricSummary s = summarize_curve_metric({0.0, 0.1, 0.3, NAN, INFINITY});
  EXPECT_NEAR(s.mean, 0.4 / 3, 1e-15);
  EXPECT_EQ(s.max, 0.3);
  EXPECT_EQ(summarize_curve_metric({}).mean, 0);
}

TEST(Pieces, CurvesAreDescribedInTheCommandLineSyntax) {
  EXPECT_EQ(describe_curve({Family::U, 12, 0, -1}), "u=12");
  EXPECT_EQ(describe_curve({Family::V, 5, 10, 40}), "v=5:10-40");
  EXPECT_EQ(describe_curve({Family::V, 5, 3, -1}), "v=5:3-end");
}

TEST(Pieces, AChartCurveHasTheTextOfItsKindAndTheIsoparametricParsesBack) {
  EXPECT_EQ(describe_chart_curve(ChartCurve{}), "");  // methods without an initial curve
  const InitialCurve iso{Family::V, 5, 10, 40};
  EXPECT_EQ(describe_chart_curve(iso), "v=5:10-40");
  EXPECT_EQ(parse_initial_curve(describe_chart_curve(iso)), iso);
  EXPECT_EQ(describe_chart_curve(VertexPath{{3, 1, 4}}), "v:3,1,4");
  EXPECT_NE(ChartCurve(iso), ChartCurve(InitialCurve{Family::U, 5, 10, 40}));
}

}  // namespace
}  // namespace unfurl
