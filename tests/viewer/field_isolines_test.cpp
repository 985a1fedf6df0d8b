#include "field_isolines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"
#include "core/flatten/mesh/mesh_growth.h"
#include "core/flatten/mesh/mesh_pieces.h"
#include "support/small_meshes.h"

namespace unfurl::viewer {
namespace {

// Distance from p to the segment a-b.
double to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

// The smallest distance from p to an edge of face f.
double to_face_edges(const TriMesh& m, int f, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    best = std::min(best, to_segment(p, m.V.row(m.F(f, k)), m.V.row(m.F(f, (k + 1) % 3))));
  return best;
}

// Some face of m has both ends of s on its edges: the segment lies in that triangle, on the surface.
bool lies_in_a_triangle(const TriMesh& m, const render::Segment3& s, double tol) {
  for (int f = 0; f < m.num_faces(); ++f)
    if (to_face_edges(m, f, s[0]) < tol && to_face_edges(m, f, s[1]) < tol) return true;
  return false;
}

TEST(IsolineLevels, SplitTheRangeIntoEqualBinsOneInTheMiddleOfEach) {
  const std::vector<double> l = isoline_levels(0.0, 1.0, 4);
  ASSERT_EQ(l.size(), 4u);
  EXPECT_DOUBLE_EQ(l[0], 0.125);
  EXPECT_DOUBLE_EQ(l[3], 0.875);
  EXPECT_TRUE(isoline_levels(1.0, 1.0, 4).empty());
  EXPECT_TRUE(isoline_levels(0.0, 1.0, 0).empty());
  EXPECT_TRUE(isoline_levels(0.0, std::numeric_limits<double>::infinity(), 3).empty());
}

// phi = x on a 10 x 10 grid of [0,1]^2: a level between two columns of vertices crosses the two
// triangles of each of the 10 quads of its column, along the straight line x = level.
TEST(FieldIsolines, OfXOnAGridAreStraightLinesTwoSegmentsPerQuadOnTheSurface) {
  const TriMesh m = test::grid_disc(10);
  const Eigen::VectorXd phi = m.V.col(0);
  const FieldIsolines iso = field_isolines(m, phi, std::vector<double>{0.25, 0.55, 0.91});
  ASSERT_EQ(iso.segments.size(), 60u);
  ASSERT_EQ(iso.level_of.size(), 60u);
  double length[3] = {0, 0, 0};
  for (size_t s = 0; s < iso.segments.size(); ++s) {
    const double level = iso.levels[static_cast<size_t>(iso.level_of[s])];
    for (const Eigen::Vector3d& p : iso.segments[s]) {
      EXPECT_NEAR(p.x(), level, 1e-12);
      EXPECT_EQ(p.z(), 0.0);
    }
    EXPECT_TRUE(lies_in_a_triangle(m, iso.segments[s], 1e-12));
    length[iso.level_of[s]] += (iso.segments[s][1] - iso.segments[s][0]).norm();
  }
  for (double l : length) EXPECT_NEAR(l, 1.0, 1e-12);  // each line crosses the whole square
}

// Heights on a sampled hemisphere: the isolines are its parallels, every point on a mesh edge (on
// the surface) and at the interpolated level; the count follows from the level: one segment per
// triangle with corners on both sides.
TEST(FieldIsolines, OfHeightOnAHemisphereLieOnItsEdgesAtTheirLevel) {
  TriMesh m;
  const int nu = 24, nv = 8;
  m.V.resize(nu * nv + 1, 3);
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * std::numbers::pi * i / nu, b = 0.5 * std::numbers::pi * j / nv;
      m.V.row(j * nu + i) << 10 * std::cos(b) * std::cos(a), 10 * std::cos(b) * std::sin(a), 10 * std::sin(b);
    }
  m.V.row(nu * nv) << 0, 0, 10;
  std::vector<Eigen::Vector3i> F;
  for (int j = 0; j + 1 < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = j * nu + i, b = j * nu + (i + 1) % nu, c = a + nu, d = b + nu;
      F.push_back({a, b, d});
      F.push_back({a, d, c});
    }
  for (int i = 0; i < nu; ++i) F.push_back({(nv - 1) * nu + i, (nv - 1) * nu + (i + 1) % nu, nu * nv});
  m.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t f = 0; f < F.size(); ++f) m.F.row(static_cast<Eigen::Index>(f)) = F[f].transpose();
  const Eigen::VectorXd phi = m.V.col(2);
  const FieldIsolines iso = field_isolines(m, phi, 5);
  ASSERT_EQ(iso.levels.size(), 5u);
  int expected = 0;
  for (double level : iso.levels)
    for (int f = 0; f < m.num_faces(); ++f) {
      int above = 0;
      for (int k = 0; k < 3; ++k) above += phi[m.F(f, k)] >= level;
      expected += above == 1 || above == 2;
    }
  EXPECT_EQ(static_cast<int>(iso.segments.size()), expected);
  EXPECT_GT(expected, 5 * nu - 1);  // each level goes all the way round
  for (size_t s = 0; s < iso.segments.size(); ++s) {
    EXPECT_TRUE(lies_in_a_triangle(m, iso.segments[s], 1e-9));
    for (const Eigen::Vector3d& p : iso.segments[s]) EXPECT_NEAR(p.z(), iso.levels[iso.level_of[s]], 1e-9);
  }
}

// NaN values (curvature on a boundary) leave their triangles out instead of failing.
TEST(FieldIsolines, TrianglesWithAnUndefinedCornerAreLeftOut) {
  const TriMesh m = test::grid_disc(4);
  Eigen::VectorXd phi = m.V.col(0);
  const int full = static_cast<int>(field_isolines(m, phi, std::vector<double>{0.6}).segments.size());
  EXPECT_EQ(full, 8);
  phi[2 * 5 + 3] = std::numeric_limits<double>::quiet_NaN();  // vertex (3, 2): x = 0.75, in 6 triangles
  const FieldIsolines iso = field_isolines(m, phi, std::vector<double>{0.6});
  EXPECT_EQ(static_cast<int>(iso.segments.size()), full - 3);  // the 3 of its triangles that x = 0.6 crosses
  EXPECT_THROW(field_isolines(m, Eigen::VectorXd::Zero(3), 2), InvalidInput);
}

// On a grid of squares of side h, the edge-path distance from the row y = 0 is j h at row j.
TEST(CurveDistance, IsTheEdgePathDistanceFromTheCurve) {
  const TriMesh m = test::grid_disc(8);
  const MeshGraph g = mesh_graph(m);
  std::vector<int> row;
  for (int i = 0; i <= 8; ++i) row.push_back(i);
  const Eigen::VectorXd d = curve_distance(g, row);
  for (int v = 0; v < m.num_vertices(); ++v) EXPECT_NEAR(d[v], m.V(v, 1), 1e-12);
  EXPECT_THROW(curve_distance(g, {0, 81}), InvalidInput);
}

// A piece grown around the middle row of a flat grid: its parallels are straight lines y = y0 +- k h,
// one per ring on each side, inside the piece and short of its outline.
TEST(PieceParallels, OnAFlatGridAreTheRowsAtEachRingDistanceFromTheCurve) {
  const TriMesh m = test::grid_disc(10);
  const MeshGraph g = mesh_graph(m);
  std::vector<int> row;
  for (int i = 0; i <= 10; ++i) row.push_back(5 * 11 + i);  // y = 0.5
  const std::vector<unsigned char> free(static_cast<size_t>(m.num_faces()), 1);
  const MeshPiece p = grow_mesh_piece(g, row, free, GrowOptions{0.05, 0.05});
  ASSERT_EQ(p.faces.size(), 200u);  // a plane develops without error: it takes the whole grid
  const Flattening flat = mesh_pieces_flattening(m, {p}, "geodesic");
  const Chart& chart = flat.charts.at(0);
  const FieldIsolines par = piece_parallels(chart, curve_distance(g, p.curve), g.mean_edge);
  // The mean edge (sides 1/10 and diagonals) is longer than the rows' spacing 0.1; levels (k - 1/2) s < 0.5.
  const double s = g.mean_edge;
  ASSERT_GT(s, 0.1);
  ASSERT_EQ(par.levels.size(), static_cast<size_t>(std::ceil(0.5 / s + 0.5) - 1));
  EXPECT_DOUBLE_EQ(par.levels[0], 0.5 * s);
  for (size_t k = 0; k < par.segments.size(); ++k) {
    const double level = par.levels[static_cast<size_t>(par.level_of[k])];
    for (const Eigen::Vector3d& q : par.segments[k]) EXPECT_NEAR(std::abs(q.y() - 0.5), level, 1e-12);
    EXPECT_TRUE(lies_in_a_triangle(m, par.segments[k], 1e-12));
  }
  // Each level: the two lines y = 0.5 +- level across the whole width.
  EXPECT_EQ(par.segments.size(), par.levels.size() * 2 * 20);
  EXPECT_THROW(piece_parallels(chart, curve_distance(g, p.curve), 0.0), InvalidInput);
}

}  // namespace
}  // namespace unfurl::viewer
