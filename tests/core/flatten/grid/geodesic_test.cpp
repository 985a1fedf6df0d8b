#include "core/flatten/grid/geodesic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/analysis/distortion.h"
#include "core/flatten/grid/pieces.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "support/flat_fit.h"

namespace unfurl {
namespace {

using Family = InitialCurve::Family;
constexpr double kNoLimit = 1e9;

GridPiece one_piece(const SampledGrid& g, const InitialCurve& c, const DevelopFn& fn) {
  PiecesOptions o;
  o.curves = {c};
  o.auto_cover = false;
  o.grow = {kNoLimit, kNoLimit};
  const std::vector<GridPiece> p = flatten_pieces(g, fn, o);
  EXPECT_EQ(p.size(), 1u);
  return p.front();
}

const DevelopFn kGeodesic = [](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
  return develop_geodesic(g, c, m, o);
};

std::vector<Eigen::Vector2d> row_points(const GridPiece& p, int j) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = p.rect.i0; i <= p.rect.i1; ++i) pts.push_back(p.p(i, j));
  return pts;
}

// Errors of a cone development against the exact disc sector (radius = slant, angle 2 pi sin a).
struct SectorErrors {
  double radius, angle, concentric, edge;
};

SectorErrors cone_errors(int n, Family family) {
  const ConeParams cp{100, 30, 0.2, 360};
  const SampledGrid g = sample_grid(*make_cone(cp), 2 * n + 1, n + 1);
  const InitialCurve c =
      family == Family::U ? InitialCurve{Family::U, n, 0, -1} : InitialCurve{Family::V, n / 2, 0, -1};
  const GridPiece p = one_piece(g, c, kGeodesic);
  EXPECT_EQ(p.rect.ni(), g.nu);
  EXPECT_EQ(p.rect.nj(), g.nv);
  const double slant = cone_slant(cp);
  const test::Circle2 base = test::fit_circle(row_points(p, g.nv - 1));
  const test::Circle2 top = test::fit_circle(row_points(p, 0));
  const Eigen::Vector2d a = p.p(0, g.nv - 1) - base.centre, b = p.p(g.nu - 1, g.nv - 1) - base.centre;
  const double angle = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
  const double exact_angle = 2 * std::numbers::pi * std::sin(cp.half_angle_deg * std::numbers::pi / 180);
  Flattening f = grid_flattening(g, {p}, "geodesic");
  const DistortionSummary s = summarize_distortion(assembled_mesh(f));
  return {std::abs(base.radius - slant) / slant + std::abs(top.radius - cp.apex_cut * slant) / slant,
          std::abs(angle - exact_angle), (base.centre - top.centre).norm() / slant, s.edge_length_error.max};
}

TEST(Geodesic, ConeDevelopsIntoItsDiscSectorWithSecondOrderError) {
  for (Family fam : {Family::U, Family::V}) {
    const SectorErrors e1 = cone_errors(16, fam), e2 = cone_errors(32, fam), e3 = cone_errors(64, fam);
    const char* name = fam == Family::U ? "around a generatrix" : "around a circle";
    // Errors shrink as h^2: the order measured between successive halvings of h is close to 2.
    for (auto [c, f, what] : {std::tuple{e1.radius, e2.radius, "radius"}, std::tuple{e2.radius, e3.radius, "radius"},
                              std::tuple{e1.edge, e2.edge, "edge"}, std::tuple{e2.edge, e3.edge, "edge"}}) {
      EXPECT_NEAR(test::convergence_order(c, f), 2.0, 0.25) << name << " " << what << " " << c << " -> " << f;
    }
    if (e1.angle > 1e-12) {
      EXPECT_NEAR(test::convergence_order(e1.angle, e2.angle), 2.0, 0.25) << name << " angle";
    }
    EXPECT_LT(e3.radius, 1e-3) << name;
    EXPECT_LT(e3.angle, 1e-3) << name;
    EXPECT_LT(e3.concentric, 1e-3) << name;
  }
}

TEST(Geodesic, ConeDevelopmentsAroundAGeneratrixAndACircleAgreeToSecondOrder) {
  auto gap = [](int n) {
    const SampledGrid g = sample_grid(*make_cone({100, 30, 0.2, 360}), 2 * n + 1, n + 1);
    const GridPiece a = one_piece(g, {Family::U, n, 0, -1}, kGeodesic);
    const GridPiece b = one_piece(g, {Family::V, n / 2, 0, -1}, kGeodesic);
    std::vector<Eigen::Vector2d> pa, pb;
    for (int i = 0; i < g.nu; ++i)
      for (int j = 0; j < g.nv; ++j) {
        pa.push_back(a.p(i, j));
        pb.push_back(b.p(i, j));
      }
    return test::rigid_rms(pa, pb);
  };
  const double e16 = gap(16), e32 = gap(32), e64 = gap(64);
  EXPECT_NEAR(test::convergence_order(e16, e32), 2.0, 0.3) << e16 << " " << e32;
  EXPECT_NEAR(test::convergence_order(e32, e64), 2.0, 0.3) << e32 << " " << e64;
}

TEST(Geodesic, CylinderDevelopsIntoARectangleToRoundingError) {
  const double R = 20, H = 50;
  const SampledGrid g = sample_grid(*make_cylinder({R, H, 360}), 33, 9);
  for (const InitialCurve& c : {InitialCurve{Family::U, 16, 0, -1}, InitialCurve{Family::V, 4, 0, -1}}) {
    const GridPiece p = one_piece(g, c, kGeodesic);
    const double width = 32 * 2 * R * std::sin(std::numbers::pi / 32);
    // Corners of a width x H rectangle, edges axis-aligned after the rigid motion.
    const Eigen::Vector2d o = p.p(0, 0), ex = p.p(32, 0) - o, ey = p.p(0, 8) - o;
    EXPECT_NEAR(ex.norm(), width, 1e-9);
    EXPECT_NEAR(ey.norm(), H, 1e-9);
    EXPECT_NEAR(ex.dot(ey), 0, 1e-9);
    EXPECT_LT((p.p(32, 8) - (o + ex + ey)).norm(), 1e-9);
    Flattening f = grid_flattening(g, {p}, "geodesic");
    EXPECT_LT(summarize_distortion(assembled_mesh(f)).edge_length_error.max, 1e-12);
    EXPECT_EQ(summarize_distortion(assembled_mesh(f)).flipped, 0);
  }
}

TEST(Geodesic, HemisphereAroundAMeridianIsThePolyconicProjection) {
  const double R = 50;
  const int n = 33;
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere", {{"radius", R}, {"max_latitude", 80}}), n, n);
  const int i0 = n / 2;
  const GridPiece p = one_piece(g, {Family::U, i0, 0, -1}, kGeodesic);
  // The initial meridian lies on the line x = 0; the equator on a straight line orthogonal to it.
  for (int j = 0; j < n; ++j) EXPECT_NEAR(p.p(i0, j).x(), 0, 1e-9);
  const int eq = n / 2;
  const Eigen::Vector2d e0 = p.p(0, eq), e1 = p.p(n - 1, eq), dir = (e1 - e0).normalized();
  for (int i = 0; i < n; ++i) {  // a straight line, orthogonal to the initial meridian
    const Eigen::Vector2d d = p.p(i, eq) - e0;
    EXPECT_NEAR(d.x() * dir.y() - d.y() * dir.x(), 0, 1e-9 * R);
  }
  EXPECT_NEAR(dir.y(), 0, 1e-9);
  const double h = std::numbers::pi / (n - 1);
  for (int j : {2, 6, 10, 22, 26, 30}) {
    const double lat = g.v[j];
    const test::Circle2 c = test::fit_circle(row_points(p, j));
    // Each parallel on a circle of radius R cot(lat) centred on the initial meridian (x = 0).
    EXPECT_NEAR(c.radius, R / std::tan(std::abs(lat)), R * 2 * h * h / std::pow(std::sin(std::abs(lat)), 2)) << lat;
    EXPECT_NEAR(c.centre.x(), 0, 1e-6 * R);
    EXPECT_LT(c.rms, 1e-6 * R);
  }
}

TEST(Geodesic, HemisphereAroundTheEquatorIsARectangle) {
  const double R = 50;
  const int n = 17;
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere", {{"radius", R}}), n, n);
  const GridPiece p = one_piece(g, {Family::V, n / 2, 0, -1}, kGeodesic);
  const Eigen::Vector2d o = p.p(0, 0), ex = p.p(n - 1, 0) - o, ey = p.p(0, n - 1) - o;
  EXPECT_NEAR(ex.dot(ey), 0, 1e-9 * R * R);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // Every point of meridian i lies on the straight line through P_i,eq orthogonal to the equator.
      const Eigen::Vector2d d = p.p(i, j) - p.p(i, n / 2);
      EXPECT_NEAR(d.dot(ex.normalized()), 0, 1e-9 * R);
    }
}

TEST(Geodesic, NoNanOnAPoleAndOnAOneStripPiece) {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 17, 9);
  for (const InitialCurve& c : {InitialCurve{Family::U, 8, 0, -1}, InitialCurve{Family::V, 0, 0, -1},
                                InitialCurve{Family::V, 8, 0, -1}, InitialCurve{Family::U, 3, 2, 3}}) {
    PiecesOptions o;
    o.curves = {c};
    o.auto_cover = false;
    o.grow = {0, 0};
    const std::vector<GridPiece> p = flatten_pieces(g, kGeodesic, o);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_TRUE(p[0].P.allFinite());
    EXPECT_GE(p[0].rect.ni(), 2);  // the minimum piece is one strip of quads
    const Flattening f = grid_flattening(g, p, "geodesic");
    EXPECT_TRUE(assembled_mesh(f).UV.allFinite());
  }
}

}  // namespace
}  // namespace unfurl
