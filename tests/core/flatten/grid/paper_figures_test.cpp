// The figures of Bennis, Vezien and Iglesias 1991 as tests: each TEST is one figure (or one claim of
// the text about a figure), run through the registry as the command line runs it, and asserts what
// the figure shows in measured terms. Where the paper's text is wrong the test asserts what happens
// instead; docs/paper_notes.md says where and why.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "core/analysis/affine_distortion.h"
#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/grid/catmull.h"
#include "core/flatten/grid/last_regions.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/cone.h"
#include "support/flat_fit.h"

namespace unfurl {
namespace {

using Family = InitialCurve::Family;
using FlatPoint = std::function<Eigen::Vector2d(int, int)>;
constexpr double kPi = std::numbers::pi;
constexpr double kNoLimit = 1e9;

// One piece grown around `c` over the whole grid (no threshold), as `unfurl flatten --curve c`.
FlattenOptions around(const InitialCurve& c) {
  FlattenOptions o;
  o.pieces.curves = {c};
  o.pieces.auto_cover = false;
  o.pieces.grow = {kNoLimit, kNoLimit};
  return o;
}

GridPiece develop(const SampledGrid& g, const std::string& method, const FlattenOptions& o) {
  const std::vector<GridPiece> p = flatten_pieces(g, develop_function(method, o), o.pieces);
  EXPECT_EQ(p.size(), 1u) << method;
  return p.front();
}

FlatPoint of(const GridPiece& p) {
  return [&p](int i, int j) { return p.p(i, j); };
}

Eigen::Vector3d M(const SampledGrid& g, int i, int j) { return g.M.row(g.index(i, j)).transpose(); }

// d_p / d_q (1: angles kept) of the quad (i-1, j-1)-(i, j), the mean over its two triangles (2.1 split).
double quad_conformal(const SampledGrid& g, const FlatPoint& P, int i, int j) {
  constexpr int tri[2][3][2] = {{{-1, -1}, {0, -1}, {-1, 0}}, {{-1, 0}, {0, -1}, {0, 0}}};
  double sum = 0;
  for (const auto& t : tri) {
    Eigen::Matrix2d f;
    const bool ok = triangle_affine_map(M(g, i + t[0][0], j + t[0][1]), M(g, i + t[1][0], j + t[1][1]),
                                        M(g, i + t[2][0], j + t[2][1]), P(i + t[0][0], j + t[0][1]),
                                        P(i + t[1][0], j + t[1][1]), P(i + t[2][0], j + t[2][1]), f);
    EXPECT_TRUE(ok);
    const Svd2 s = svd2(f);
    sum += s.s1 / std::abs(s.s2);
  }
  return sum / 2;
}

// Mean quad_conformal of the strip of quads between C_(i-1). and C_i. (by_u) or C_.(j-1) and C_.j.
double strip_conformal(const SampledGrid& g, const FlatPoint& P, int k, bool by_u) {
  double sum = 0;
  const int n = by_u ? g.nv : g.nu;
  for (int l = 1; l < n; ++l) sum += by_u ? quad_conformal(g, P, k, l) : quad_conformal(g, P, l, k);
  return sum / (n - 1);
}

// Distance of `q` from the straight line through a and b.
double off_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = (b - a).normalized(), r = q - a;
  return std::abs(d.x() * r.y() - d.y() * r.x());
}

// Intersection of the lines a + s (b - a) and c + t (d - c).
Eigen::Vector2d intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                          const Eigen::Vector2d& d) {
  Eigen::Matrix2d A;
  A.col(0) = b - a;
  A.col(1) = c - d;
  const Eigen::Vector2d st = A.colPivHouseholderQr().solve(c - a);
  return a + st[0] * (b - a);
}

double angle_between(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
}

std::vector<Eigen::Vector2d> row(const GridPiece& p, int j) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = p.rect.i0; i <= p.rect.i1; ++i) pts.push_back(p.p(i, j));
  return pts;
}

std::vector<Eigen::Vector2d> all_points(const GridPiece& p) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = p.rect.i0; i <= p.rect.i1; ++i)
    for (int j = p.rect.j0; j <= p.rect.j1; ++j) pts.push_back(p.p(i, j));
  return pts;
}

// Fig. 2 (section 2.2, the authors' earlier revolution method): the cone developed around a
// generatrix, parallels laid as straight lines orthogonal to it, is a triangle, not the disc sector
// of its true development: straight sides meeting at the apex, a straight base, an apex angle of
// 2 atan(pi sin a) instead of 2 pi sin a, and Cr (eq. 1) of each generatrix sqrt(1 + (k c)^2) - 1.
TEST(PaperFigures, Fig2ConeByRevolutionIsATriangleNotASector) {
  const ConeParams cp{100, 30, 0.1, 360};
  const int nu = 33, nv = 17, i0 = nu / 2;
  const SampledGrid g = sample_grid(*make_cone(cp), nu, nv);
  const GridPiece p = develop(g, "revolution", around({Family::U, i0, 0, -1}));
  ASSERT_EQ(p.rect.ni(), nu);
  const double a = cp.half_angle_deg * kPi / 180, slant = cone_slant(cp), t0 = cp.apex_cut * slant;
  const double chord = 2 * std::sin(a) * std::sin(kPi / (nu - 1));  // chord of a circle step per unit t
  for (int j = 0; j < nv; ++j)  // every parallel straight, orthogonal to the initial generatrix (x = 0)
    for (int i = 0; i < nu; ++i) EXPECT_NEAR(p.p(i, j).y(), p.p(i0, j).y(), 1e-9);
  for (int i : {0, nu - 1})  // both outer generatrices straight
    for (int j = 1; j < nv - 1; ++j) EXPECT_LT(off_line(p.p(i, 0), p.p(i, nv - 1), p.p(i, j)), 1e-9);
  // The sides meet at the image of the (cut off) apex, on the initial generatrix t0 before its start.
  const Eigen::Vector2d apex = intersect(p.p(0, 0), p.p(0, nv - 1), p.p(nu - 1, 0), p.p(nu - 1, nv - 1));
  const Eigen::Vector2d dir = (p.p(i0, nv - 1) - p.p(i0, 0)).normalized();
  EXPECT_LT((apex - (p.p(i0, 0) - t0 * dir)).norm(), 1e-9 * slant);
  const double angle = angle_between(p.p(0, nv - 1) - apex, p.p(nu - 1, nv - 1) - apex);
  EXPECT_NEAR(angle, 2 * std::atan(i0 * chord), 1e-9);
  EXPECT_NEAR(angle, 2 * std::atan(kPi * std::sin(a)), 5e-3);  // 115 degrees
  EXPECT_GT(2 * kPi * std::sin(a) - angle, 1.0);               // the sector's is 180 degrees
  // Not an arc: the base's corners lie 1 / cos(angle / 2) further from the apex than its middle.
  EXPECT_NEAR((p.p(0, nv - 1) - apex).norm() / (p.p(i0, nv - 1) - apex).norm(), 1 / std::cos(angle / 2), 1e-9);
  // All the error on the generatrices C_i., i != i0 (eq. 1), growing with the distance from i0.
  for (int i = 0; i < nu; ++i) {
    const double k = std::abs(i - i0);
    EXPECT_NEAR(p.curve_metric[size_t(i)], std::sqrt(1 + k * k * chord * chord) - 1, 1e-9) << i;
  }
}

// Fig. 8 a-b (section 3.5): the geodesic curvature development of the cone around a generatrix (a)
// and around a circle (b) is its proper development, the disc sector of radius slant and angle
// 2 pi sin a, both the same; on the paper's cone of 1281 points (61 x 21), with no problem found.
TEST(PaperFigures, Fig8abConeByGeodesicIsItsSectorAroundAGeneratrixAndACircle) {
  const ConeParams cp{100, 30, 0.1, 360};
  const int nu = 61, nv = 21;
  const SampledGrid g = sample_grid(*make_cone(cp), nu, nv);
  ASSERT_EQ(g.nu * g.nv, 1281);
  const double slant = cone_slant(cp), sector = 2 * kPi * std::sin(cp.half_angle_deg * kPi / 180);
  std::vector<GridPiece> dev;
  for (const InitialCurve& c : {InitialCurve{Family::U, nu / 2, 0, -1}, InitialCurve{Family::V, nv / 2, 0, -1}}) {
    const GridPiece p = develop(g, "geodesic", around(c));
    const test::Circle2 base = test::fit_circle(row(p, nv - 1)), top = test::fit_circle(row(p, 0));
    // To chord order (the circles are polygons of 60 chords): 1e-3 here, against 0.5 for Fig. 2's triangle.
    EXPECT_NEAR(base.radius / slant, 1, 2e-3);
    EXPECT_NEAR(top.radius / slant, cp.apex_cut, 2e-3);
    EXPECT_LT(base.rms, 1e-3 * slant);
    EXPECT_LT((base.centre - top.centre).norm(), 1e-3 * slant);  // concentric
    EXPECT_NEAR(angle_between(p.p(0, nv - 1) - base.centre, p.p(nu - 1, nv - 1) - base.centre), sector, 4e-3);
    EXPECT_TRUE(check_flattening(flatten_grid(g, "geodesic", around(c))).empty());
    dev.push_back(p);
  }
  EXPECT_LT(test::rigid_rms(all_points(dev[0]), all_points(dev[1])), 1e-3 * slant);  // "the same result"
}

// Fig. 8 c (section 3.5): the hemisphere around its central meridian. The meridian and the equator
// develop onto straight lines, each parallel onto a circle of radius R cot(lat); the paper calls it
// Bonne's projection, but each circle has its own centre, R (lat + cot lat) up the meridian from the
// equator: the polyconic projection (Bonne's parallels are concentric).
TEST(PaperFigures, Fig8cHemisphereAroundAMeridianIsPolyconicNotBonne) {
  const double R = 50;
  const int n = 33, i0 = n / 2, eq = n / 2;
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere", {{"radius", R}, {"max_latitude", 80}}), n, n);
  const GridPiece p = develop(g, "geodesic", around({Family::U, i0, 0, -1}));
  for (int k = 1; k < n - 1; ++k) {
    EXPECT_LT(off_line(p.p(i0, 0), p.p(i0, n - 1), p.p(i0, k)), 1e-9 * R);  // the meridian: straight
    EXPECT_LT(off_line(p.p(0, eq), p.p(n - 1, eq), p.p(k, eq)), 1e-9 * R);  // the equator: straight
  }
  const Eigen::Vector2d up = (p.p(i0, n - 1) - p.p(i0, eq)).normalized();
  const double h = (g.v[1] - g.v[0]);
  std::vector<double> centre_height;
  for (int j : {2, 6, 10, 12, 20, 22, 26, 30}) {
    const double lat = g.v[j], s = lat > 0 ? 1 : -1;
    const test::Circle2 c = test::fit_circle(row(p, j));
    const double tol = R * 2 * h * h / std::pow(std::sin(lat), 2);
    EXPECT_NEAR(c.radius, R / std::tan(std::abs(lat)), tol) << lat;
    // Its centre on the developed meridian, R cot|lat| beyond the parallel, towards its pole.
    const Eigen::Vector2d from_eq = c.centre - p.p(i0, eq);
    EXPECT_NEAR(off_line(p.p(i0, 0), p.p(i0, n - 1), c.centre), 0, 1e-6 * R);
    EXPECT_NEAR(from_eq.dot(up), s * R * (std::abs(lat) + 1 / std::tan(std::abs(lat))), tol + R * h * h) << lat;
    centre_height.push_back(s * from_eq.dot(up));
  }
  // Not Bonne's: the centres of the northern parallels spread over more than a radius.
  EXPECT_GT(centre_height[3] - centre_height[0], R);
}

// Fig. 8 d (section 3.5): the hemisphere around the equator is a rectangle: the equator straight,
// every meridian straight, orthogonal to it and of the same length pi R. The project then makes each
// pole one point of the pattern (docs/paper_notes.md, poles): the rectangle's top and bottom edges
// are each one point in the flattening, which has no problem for check_flattening.
TEST(PaperFigures, Fig8dHemisphereAroundTheEquatorIsARectangle) {
  const double R = 50;
  const int n = 17, eq = n / 2;
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere", {{"radius", R}}), n, n);
  const FlattenOptions o = around({Family::V, eq, 0, -1});
  const GridPiece p = develop(g, "geodesic", o);
  const double meridian = 2 * R * std::sin(kPi / (n - 1) / 2) * (n - 1);  // chord length pole to pole
  const Eigen::Vector2d ex = (p.p(n - 1, eq) - p.p(0, eq)).normalized();
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR((p.p(i, n - 1) - p.p(i, 0)).norm(), meridian, 1e-9 * R) << i;
    EXPECT_NEAR((p.p(i, n - 1) - p.p(i, 0)).dot(ex), 0, 1e-9 * R) << i;
    for (int j = 1; j < n - 1; ++j) EXPECT_LT(off_line(p.p(i, 0), p.p(i, n - 1), p.p(i, j)), 1e-9 * R);
    EXPECT_LT(off_line(p.p(0, eq), p.p(n - 1, eq), p.p(i, eq)), 1e-9 * R);
  }
  EXPECT_NEAR((p.p(n - 1, n - 1) - p.p(0, n - 1)).norm(), meridian, 1e-9 * R);  // the pole row: pi R wide
  // In the flattening each pole row is one point: the two poles pi R apart on the middle meridian.
  const Flattening f = flatten_grid(g, "geodesic", o);
  const Chart& c = f.charts.at(0);
  std::vector<Eigen::Vector2d> poles;
  for (int t = 0; t < c.mesh.num_faces(); ++t)
    for (int q = 0; q < 3; ++q)
      if (std::abs(std::abs(c.mesh.V(c.mesh.F(t, q), 2)) - R) < 1e-9 * R) {
        const Eigen::Vector2d uv = c.mesh.UV.row(c.mesh.FUV(t, q)).transpose();
        bool known = false;
        for (const Eigen::Vector2d& k : poles) known = known || (k - uv).norm() < 1e-9 * R;
        if (!known) poles.push_back(uv);
      }
  ASSERT_EQ(poles.size(), 2u);
  EXPECT_NEAR((poles[0] - poles[1]).norm(), meridian, 1e-9 * R);
  EXPECT_TRUE(check_flattening(f).empty());
}

// Fig. 9 (section 3.5): a checkerboard on the cone by three methods, on the paper's 61 x 21 cone.
// Catmull (9 a-b): squares squeezed along the circles towards the tip, no visible seam for a
// repeated pattern (the two sides of the seam differ by one translation). Revolution (9 c-d): little
// distortion beside the initial generatrix, more and more towards the cut. Geodesic curvature (9 e-f):
// no distortion, but a seam no repeated pattern hides (its sides differ by a rotation).
TEST(PaperFigures, Fig9CheckerboardOnTheConeByThreeMethods) {
  const ConeParams cp{100, 30, 0.1, 360};
  const int nu = 61, nv = 21, i0 = nu / 2;
  const SampledGrid g = sample_grid(*make_cone(cp), nu, nv);
  const double slant = cone_slant(cp);
  // Catmull: the squares' aspect d_p / d_q over 4 in the strip at the tip, under 2 at the base, falling
  // from the tip to the middle; the seam's two sides one translation apart for every j.
  const MatrixX2d uv = catmull_uv(g);
  const FlatPoint cat = [&](int i, int j) { return Eigen::Vector2d(uv.row(g.index(i, j)).transpose()); };
  std::vector<double> cat_strip;
  for (int j = 1; j < nv; ++j) cat_strip.push_back(strip_conformal(g, cat, j, false));
  EXPECT_GT(cat_strip.front(), 4);
  EXPECT_LT(cat_strip.back(), 2);
  for (int j = 1; j < nv / 2; ++j) EXPECT_LT(cat_strip[size_t(j)], cat_strip[size_t(j - 1)]) << j;
  const Eigen::Vector2d shift = cat(nu - 1, 0) - cat(0, 0);
  for (int j = 0; j < nv; ++j) EXPECT_LT((cat(nu - 1, j) - cat(0, j) - shift).norm(), 1e-9 * slant) << j;
  // Revolution: the strip beside the initial generatrix almost undistorted, every next strip worse,
  // over 3 at the cut.
  const GridPiece rev = develop(g, "revolution", around({Family::U, i0, 0, -1}));
  std::vector<double> rev_strip;
  for (int i = i0 + 1; i < nu; ++i) rev_strip.push_back(strip_conformal(g, of(rev), i, true));
  EXPECT_LT(rev_strip.front(), 1.05);
  EXPECT_GT(rev_strip.back(), 3);
  for (size_t k = 1; k < rev_strip.size(); ++k) EXPECT_GT(rev_strip[k], rev_strip[k - 1]) << k;
  // Geodesic curvature: no distortion to chord order; the seam's sides a rotation by the sector's
  // angle apart, |gap| = 2 t sin(sector / 2) growing from tip to base: no translation hides it.
  const GridPiece geo = develop(g, "geodesic", around({Family::U, i0, 0, -1}));
  for (int i = 1; i < nu; ++i)
    for (int j = 1; j < nv; ++j) EXPECT_LT(quad_conformal(g, of(geo), i, j), 1.01) << i << " " << j;
  const double sector = 2 * kPi * std::sin(cp.half_angle_deg * kPi / 180);
  for (int j = 0; j < nv; ++j) {
    const double t = (M(g, 0, j) - Eigen::Vector3d(0, 0, cp.height)).norm();
    EXPECT_NEAR((geo.p(nu - 1, j) - geo.p(0, j)).norm() / t, 2 * std::sin(sector / 2), 5e-3) << j;  // chord order
  }
  EXPECT_GT((geo.p(nu - 1, nv - 1) - geo.p(0, nv - 1)).norm() - (geo.p(nu - 1, 0) - geo.p(0, 0)).norm(), slant);
  // Through the registry, as `unfurl flatten`: no problem in any. Fig. 2's text says the revolution
  // method has "fewer distortions than Catmull's": true of lengths, not of angles on the whole cone.
  const FlattenOptions o = around({Family::U, i0, 0, -1});
  const Flattening fc = flatten_grid(g, "catmull"), fr = flatten_grid(g, "revolution", o),
                   fg = flatten_grid(g, "geodesic", o);
  for (const Flattening* f : {&fc, &fr, &fg}) EXPECT_TRUE(check_flattening(*f).empty()) << f->method;
  const DistortionSummary sc = summarize_distortion(assembled_mesh(fc)), sr = summarize_distortion(assembled_mesh(fr)),
                          sg = summarize_distortion(assembled_mesh(fg));
  EXPECT_LT(sr.edge_length_error.mean, sc.edge_length_error.mean);
  EXPECT_GT(sr.conformal.mean, sc.conformal.mean);
  EXPECT_LT(sg.conformal.max, 1.01);
  EXPECT_LT(sg.edge_length_error.max, 2e-3);
}

// Fig. 12 a-d (section 4.3): the hemisphere (about 300 points: 17 x 17) developed by section 4.1
// around the central meridian (a) and around the equator (c), before relaxation (max_iterations 0)
// and after (b, d). With the default energy relaxation the paper's claims hold: angles and lengths
// better kept and the worst distortion cut by more than half (better distributed), and b and d
// "almost the same" (a hundredth of a millimetre apart, where a and c are ten millimetres apart).
// With the paper's own centroid rule they do not all hold: around the meridian it stops by its rule
// after 13 iterations (the paper: 6) with every measure worse than before it started.
TEST(PaperFigures, Fig12HemisphereBeforeAndAfterRelaxation) {
  const int n = 17;
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), n, n);
  const std::array<FlattenOptions, 2> start = {around({Family::U, n / 2, 0, -1}), around({Family::V, n / 2, 0, -1})};
  std::array<GridPiece, 2> relaxed, unrelaxed;
  for (size_t k = 0; k < 2; ++k) {
    FlattenOptions before = start[k];
    before.relax.max_iterations = 0;
    unrelaxed[k] = develop(g, "relax", before);
    relaxed[k] = develop(g, "relax", start[k]);
    EXPECT_EQ(unrelaxed[k].iterations, 0);
    EXPECT_TRUE(relaxed[k].converged);
    const Flattening fa = flatten_grid(g, "relax", before), fb = flatten_grid(g, "relax", start[k]);
    EXPECT_TRUE(check_flattening(fa).empty()) << k;
    EXPECT_TRUE(check_flattening(fb).empty()) << k;
    const DistortionSummary a = summarize_distortion(assembled_mesh(fa)), b = summarize_distortion(assembled_mesh(fb));
    EXPECT_LT(b.conformal.mean, a.conformal.mean) << k;
    EXPECT_LT(b.edge_length_error.mean, 0.6 * a.edge_length_error.mean) << k;
    EXPECT_LT(b.conformal.max, 0.5 * a.conformal.max) << k;
    EXPECT_LT(b.isometric.max, 0.5 * a.isometric.max) << k;
    // The paper's rule: stops by its own test within 20 iterations (the paper: 6 and about 16).
    FlattenOptions paper = start[k];
    paper.relax.relaxation = RelaxOptions::Relaxation::Centroid;
    const Flattening fp = flatten_grid(g, "relax", paper);
    EXPECT_TRUE(fp.converged) << k;
    EXPECT_LE(fp.iterations, 20) << k;
    const DistortionSummary c = summarize_distortion(assembled_mesh(fp));
    if (k == 0) {  // around the meridian: worse than the unrelaxed development on every measure
      EXPECT_GT(c.conformal.mean, a.conformal.mean);
      EXPECT_GT(c.edge_length_error.mean, a.edge_length_error.mean);
      EXPECT_GT(c.conformal.max, a.conformal.max);
    } else {  // around the equator: lengths better, angles not
      EXPECT_LT(c.edge_length_error.mean, a.edge_length_error.mean);
      EXPECT_GT(c.conformal.mean, a.conformal.mean);
    }
  }
  // Pieces come back on the grid's own indices, whichever family they grew from: compare point by point.
  EXPECT_GT(test::rigid_rms(all_points(unrelaxed[0]), all_points(unrelaxed[1])), 5.0);  // mm
  EXPECT_LT(test::rigid_rms(all_points(relaxed[0]), all_points(relaxed[1])), 0.01);     // mm, R = 50
}

// Fig. 13 (section 4.3): the sphere in four equal pieces, a meridian for each, relaxed. Four pieces
// that cover every quad exactly once, congruent, with no problem for check_flattening, and far less
// distortion than Catmull's mapping of the whole sphere (squares "strongly deformed beside the pole").
TEST(PaperFigures, Fig13SphereInFourPiecesThatCoverIt) {
  const int nu = 33, nv = 17;
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), nu, nv);
  // The threshold that stops a piece grown around C_4. at C_8.: its metric there (of the development,
  // on which growth is decided), as `--curve u=4 --curve u=12 --curve u=20 --curve u=28 --threshold T`.
  FlattenOptions probe = around({Family::U, 4, 0, -1});
  probe.relax.max_iterations = 0;
  const GridPiece whole = develop(g, "relax", probe);
  ASSERT_GT(whole.curve_metric[9], whole.curve_metric[8] * 1.1);
  FlattenOptions o;
  o.pieces.auto_cover = false;
  for (int i : {4, 12, 20, 28}) o.pieces.curves.push_back({Family::U, i, 0, -1});
  const double T = whole.curve_metric[8] * (1 + 1e-6);
  o.pieces.grow = {T, T};
  const std::vector<GridPiece> pieces = flatten_pieces(g, develop_function("relax", o), o.pieces);
  ASSERT_EQ(pieces.size(), 4u);
  std::vector<int> owner(size_t((nu - 1) * (nv - 1)), 0);
  for (size_t k = 0; k < 4; ++k) {
    const IndexRect& r = pieces[k].rect;
    EXPECT_EQ(r.i0, 8 * int(k));
    EXPECT_EQ(r.i1, 8 * int(k) + 8);
    EXPECT_TRUE(pieces[k].converged);
    for (int i = r.i0 + 1; i <= r.i1; ++i)
      for (int j = r.j0 + 1; j <= r.j1; ++j) ++owner[size_t((i - 1) * (nv - 1) + (j - 1))];
    // Four equal pieces: each the first one turned about the axis.
    EXPECT_LT(test::rigid_rms(all_points(pieces[0]), all_points(pieces[k])), 1e-9);
  }
  for (int c : owner) EXPECT_EQ(c, 1);  // every quad in exactly one piece
  const Flattening f = flatten_grid(g, "relax", o);
  EXPECT_EQ(f.num_pieces, 4);
  EXPECT_TRUE(check_flattening(f).empty());
  const DistortionSummary s = summarize_distortion(assembled_mesh(f)),
                          c = summarize_distortion(assembled_mesh(flatten_grid(g, "catmull")));
  EXPECT_LT(s.conformal.max, 1.25);
  EXPECT_GT(c.conformal.max, 2.5);
  EXPECT_LT(s.isometric.mean - 1, 0.2 * (c.isometric.mean - 1));
}

// Fig. 14 (section 5) as the paper does it, a method per piece: the shoe last's sole, "relatively
// flat", developed by geodesic curvature preservation, both sides relaxed.
TEST(PaperFigures, Fig14ShoeLastSoleByGeodesicSidesRelaxed) {
  const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), 41, 41);
  const Flattening mixed = flatten_last_regions(g, LastRegionMethods{"geodesic", "relax", "relax"});
  const Flattening geo = flatten_last_regions(g, "geodesic"), rel = flatten_last_regions(g, "relax");
  EXPECT_EQ(mixed.method, "geodesic,relax,relax");
  EXPECT_EQ(geo.method, "geodesic");
  ASSERT_EQ(mixed.num_pieces, 3);
  EXPECT_TRUE(check_flattening(mixed).empty());
  // Each piece is the one its method makes alone: the sole geodesic's, the sides the relaxation's.
  const std::array<const Flattening*, 3> same = {&geo, &rel, &rel};
  for (size_t k = 0; k < 3; ++k) {
    const Chart& c = mixed.charts[k];
    EXPECT_EQ(c.figures.method, k == 0 ? "geodesic" : "relax");
    EXPECT_EQ(c.figures.metric, k == 0 ? "Cr" : "C(C_i.)");
    EXPECT_EQ(c.id, same[k]->charts[k].id);
    EXPECT_EQ(c.mesh.UV, same[k]->charts[k].mesh.UV) << k;
    EXPECT_EQ(c.mesh.F, same[k]->charts[k].mesh.F) << k;
  }
  EXPECT_NE(mixed.charts[1].id, geo.charts[1].id);
  // The paper's reasons: the sole is the flattest region (the geodesic development distorts its
  // angles least of the three), and the relaxation lowers the sides' worst distortion.
  const std::vector<DistortionSummary> m = summarize_pieces(assembled_mesh(mixed), mixed.piece, 3),
                                       gs = summarize_pieces(assembled_mesh(geo), geo.piece, 3);
  EXPECT_LT(gs[0].conformal.mean, gs[1].conformal.mean);
  EXPECT_LT(gs[0].conformal.mean, gs[2].conformal.mean);
  for (size_t k : {1u, 2u}) {
    EXPECT_LT(m[k].conformal.max, 0.8 * gs[k].conformal.max) << k;
    EXPECT_LT(m[k].edge_length_error.max, 0.5 * gs[k].edge_length_error.max) << k;
  }
  // The command line's form of the methods, and what it refuses.
  EXPECT_EQ(parse_last_region_methods("geodesic,relax,relax"), (LastRegionMethods{"geodesic", "relax", "relax"}));
  for (const char* bad : {"geodesic,relax", "geodesic,relax,relax,relax", "geodesic,,relax", "geodesic,lscm,relax",
                          "catmull,relax,relax", "geodesic,relx,relax"})
    EXPECT_THROW(parse_last_region_methods(bad), InvalidInput) << bad;
}

// The conic claim (section 3.5, after Fig. 8 c): "when the initial curve is not a great circle, the
// development provides a cone (a conic projection)". Around the parallel of latitude 30 degrees the
// geodesic curvature development of the hemisphere is the equidistant conic projection with that
// standard parallel: parallels on concentric circles of radius R cot(30) - (arc from 30 degrees),
// meridians on straight lines through their centre, each parallel spanning pi sin(30) radians.
TEST(PaperFigures, ConicClaimAParallelThatIsNotAGreatCircleGivesAConicProjection) {
  const double R = 50;
  const int n = 33;
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere", {{"radius", R}, {"max_latitude", 80}}), n, n);
  const int j0 = 22;
  const double lat0 = g.v[j0];
  ASSERT_NEAR(lat0, kPi / 6, 1e-12);
  const GridPiece p = develop(g, "geodesic", around({Family::V, j0, 0, -1}));
  const test::Circle2 c0 = test::fit_circle(row(p, j0));
  // The standard parallel keeps its geodesic curvature: radius R cot(30), to chord order.
  EXPECT_NEAR(c0.radius / (R / std::tan(lat0)), 1, 2e-3);
  const double chord = 2 * R * std::sin((g.v[1] - g.v[0]) / 2);
  for (int j = 0; j < n; ++j) {
    const test::Circle2 c = test::fit_circle(row(p, j));
    EXPECT_LT((c.centre - c0.centre).norm(), 1e-9 * R) << j;             // concentric
    EXPECT_LT(c.rms, 1e-9 * R) << j;                                     // circles
    EXPECT_NEAR(c.radius, c0.radius - chord * (j - j0), 1e-9 * R) << j;  // equidistant along meridians
    EXPECT_NEAR(angle_between(p.p(0, j) - c.centre, p.p(n - 1, j) - c.centre), kPi * std::sin(lat0), 2e-3) << j;
  }
  for (int i = 0; i < n; ++i) EXPECT_LT(off_line(p.p(i, 0), p.p(i, n - 1), c0.centre), 1e-9 * R) << i;
  EXPECT_TRUE(check_flattening(flatten_grid(g, "geodesic", around({Family::V, j0, 0, -1}))).empty());
}

}  // namespace
}  // namespace unfurl
