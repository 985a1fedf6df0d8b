#include "core/flatten/grid/develop_centroid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/relax.h"
#include "core/flatten/grid/relax_fixtures.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "support/flat_fit.h"

namespace unfurl {
namespace {

using test::all_finite;
using test::energy_options;
using test::hemisphere;
using test::kInf;
using test::kWhole;
using test::points;
using test::whole_development;
using test::with_update;

TEST(RelaxDevelopment, CylinderIsDevelopedExactly) {
  // K = 0 and every projected angle is a right or straight angle: all candidates coincide.
  const SampledGrid g = sample_grid(*make_cylinder({25, 40, 120}), 17, 9);
  const GridPiece dev = whole_development(g);
  ASSERT_EQ(dev.rect.ni(), 17);
  EXPECT_LT(mean_dispersion(g, dev), 1e-24);
  EXPECT_LT(piece_edge_error(g, dev), 1e-13);
  // The chord rectangle: u steps of 2 R sin(du / 2), v steps of H / 8.
  const double chord = 2 * 25 * std::sin(120.0 / 16 * std::numbers::pi / 180 / 2);
  MatrixX2d R(dev.P.rows(), 2);
  for (int i = 0; i < 17; ++i)
    for (int j = 0; j < 9; ++j) R.row(dev.local(i, j)) << i * chord, j * 40.0 / 8;
  EXPECT_LT(test::rigid_rms(points(dev.P), points(R)), 1e-10);
  // Orientation: u towards +x when the initial curve runs along +y.
  EXPECT_GT(dev.p(16, 0).x(), dev.p(0, 0).x());
  // Relaxation has nothing to do: dispersion is already at the floor.
  const RelaxResult r = relax_piece(g, dev);
  EXPECT_TRUE(r.piece.converged);
  EXPECT_EQ(r.piece.iterations, 0);
  EXPECT_LT(r.dispersion.front(), 1e-24);
}

TEST(RelaxDevelopment, ConeMatchesItsDevelopmentToChordOrder) {
  // The geodesic development (section 3) of a cone is its disc sector with chord lengths kept; the
  // section 4.1 development must agree with it, and keep edge lengths, to second order in the step.
  std::vector<double> dsp, edge, gap;
  for (int n : {17, 33, 65}) {
    const SampledGrid g = sample_grid(*make_cone({100, 30, 0.1, 120}), n, n);
    const GridPiece dev = whole_development(g);
    const GridPiece geo = develop_geodesic(g, {InitialCurve::Family::U, n / 2}, QuadMask::all_free(n, n), kWhole);
    dsp.push_back(mean_dispersion(g, dev));
    edge.push_back(summarize_distortion(piece_mesh(g, dev)).edge_length_error.mean);
    gap.push_back(test::rigid_rms(points(dev.P), points(geo.P)));
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(test::convergence_order(edge[size_t(k)], edge[size_t(k) + 1]), 1.8) << k;
    EXPECT_GT(test::convergence_order(gap[size_t(k)], gap[size_t(k) + 1]), 1.8) << k;
    EXPECT_GT(test::convergence_order(dsp[size_t(k)], dsp[size_t(k) + 1]), 4.0) << k;
  }
  EXPECT_LT(edge[2], 1e-5);
}

TEST(RelaxDevelopment, MetricIsTheSection41Formula) {
  const SampledGrid g = hemisphere(17);
  const GridPiece dev = whole_development(g);
  const int i0 = 8, j1 = 0, j2 = 16;
  auto rel = [&](int ai, int aj, int bi, int bj) {
    const double d3 = (g.point(ai, aj) - g.point(bi, bj)).norm();
    return std::abs(d3 - (dev.p(ai, aj) - dev.p(bi, bj)).norm()) / d3;
  };
  for (int i : {3, 7, 9, 16}) {
    double sum = 0;
    for (int k = j1; k < j2; ++k) sum += rel(i, k, i, k + 1);
    for (int k = std::min(i, i0); k < std::max(i, i0); ++k) sum += rel(k, j1, k + 1, j1) + rel(k, j2, k + 1, j2);
    const int I = std::abs(i - i0), J = j2 - j1;
    EXPECT_NEAR(dev.curve_metric[size_t(i)], sum / (2 * I + J), 1e-15) << i;
  }
  EXPECT_EQ(dev.curve_metric[size_t(i0)], 0);
}

TEST(RelaxDevelopment, ScanningFromTheCentreKeepsTheEquatorSymmetry) {
  // Around a meridian, the hemisphere is symmetric in latitude; scanning every curve from its central
  // point outwards (section 4.1) keeps that symmetry (scanning end to end would not).
  const SampledGrid g = hemisphere(17);
  const GridPiece dev = whole_development(g);
  const Eigen::Vector2d c = dev.p(8, 8);
  const Eigen::Vector2d axis = (dev.p(8, 16) - dev.p(8, 0)).normalized();  // the straight meridian
  double worst = 0;
  for (int i = 0; i < 17; ++i)
    for (int j = 0; j < 17; ++j) {
      const Eigen::Vector2d a = dev.p(i, j) - c, b = dev.p(i, 16 - j) - c;
      // Mirror of b about the line through c orthogonal to the meridian.
      const Eigen::Vector2d mb = b - 2 * b.dot(axis) * axis;
      worst = std::max(worst, (a - mb).norm());
    }
  EXPECT_LT(worst, 1e-9);
}

TEST(RelaxDevelopment, LowerThresholdNeverGivesALargerPiece) {
  const SampledGrid g = hemisphere(33, 85);
  int previous = 0;
  for (double t : {0.0, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, kInf}) {
    const GridPiece p = develop_centroid(g, {InitialCurve::Family::U, 16}, QuadMask::all_free(33, 33), {t, t});
    EXPECT_GE(p.rect.ni(), previous) << t;
    previous = p.rect.ni();
    for (int i = p.rect.i0; i <= p.rect.i1; ++i)
      if (i != 16 && p.notes.empty()) {
        EXPECT_LE(p.curve_metric[size_t(i - p.rect.i0)], t);
      }
  }
  EXPECT_EQ(previous, 33);
}

TEST(RelaxDevelopment, ThresholdZeroKeepsOneStripWithANote) {
  const SampledGrid g = hemisphere(17);
  const GridPiece p = develop_relax(g, {InitialCurve::Family::U, 8}, QuadMask::all_free(17, 17), {0, 0});
  EXPECT_EQ(p.rect.ni(), 2);
  ASSERT_FALSE(p.notes.empty());
  EXPECT_NE(p.notes.front().find("minimum strip"), std::string::npos);
  EXPECT_TRUE(p.P.allFinite());
}

TEST(RelaxDevelopment, OneRowPieceIsAlreadyRelaxed) {
  // With every quad taken only the initial curve is left: its geodesic-curvature candidates agree.
  const SampledGrid g = hemisphere(17);
  QuadMask mask = QuadMask::all_free(17, 17);
  for (int i = 1; i < 17; ++i)
    for (int j = 1; j < 17; ++j) mask.take(i, j);
  const GridPiece dev = develop_centroid(g, {InitialCurve::Family::U, 8}, mask, kWhole);
  ASSERT_EQ(dev.rect.ni(), 1);
  for (auto rule : {RelaxOptions::Update::Jacobi, RelaxOptions::Update::Damped, RelaxOptions::Update::GaussSeidel}) {
    const RelaxResult r = relax_piece(g, dev, with_update(rule));
    EXPECT_TRUE(all_finite(r));
    EXPECT_TRUE(r.piece.converged);
    EXPECT_LT(r.dispersion.front(), 1e-20);
  }
  const RelaxResult e = relax_piece(g, dev, energy_options());
  EXPECT_TRUE(e.piece.P.allFinite());
  EXPECT_LT(piece_edge_error(g, e.piece), 1e-9);
}

TEST(RelaxDevelopment, PoleRowsGiveNoNaN) {
  // max_latitude 90: a whole row of samples meets each pole (zero-length chords).
  const SampledGrid g = hemisphere(17, 90);
  const SampledGrid gt = transpose_grid(g);
  for (const SampledGrid* gg : {&g, &gt}) {
    const GridPiece dev = whole_development(*gg);
    ASSERT_TRUE(dev.P.allFinite());
    for (auto rule : {RelaxOptions::Update::Jacobi, RelaxOptions::Update::Damped, RelaxOptions::Update::GaussSeidel}) {
      const RelaxResult r = relax_piece(*gg, dev, with_update(rule));
      EXPECT_TRUE(all_finite(r));
      const DistortionSummary s = summarize_distortion(piece_mesh(*gg, r.piece));
      EXPECT_TRUE(std::isfinite(s.conformal.mean) && std::isfinite(s.edge_length_error.mean));
    }
    const RelaxResult e = relax_piece(*gg, dev, energy_options());
    EXPECT_TRUE(all_finite(e));
    EXPECT_TRUE(e.piece.converged);
  }
}

TEST(RelaxDevelopment, RejectsBadInput) {
  const SampledGrid g = hemisphere(9);
  const QuadMask m = QuadMask::all_free(9, 9);
  EXPECT_THROW(develop_centroid(g, {InitialCurve::Family::V, 4}, m, kWhole), InvalidInput);
  EXPECT_THROW(develop_centroid(g, {InitialCurve::Family::U, 9}, m, kWhole), InvalidInput);
  EXPECT_THROW(develop_centroid(g, {InitialCurve::Family::U, 4}, m, {-1, 0}), InvalidInput);
  const GridPiece p = whole_development(g);
  RelaxOptions o;
  o.update = RelaxOptions::Update::Damped;
  o.omega = 0;
  EXPECT_THROW(relax_piece(g, p, o), InvalidInput);
  GridPiece bad = p;
  bad.rect.i1 = 9;
  EXPECT_THROW(relax_piece(g, bad), InvalidInput);
}

}  // namespace
}  // namespace unfurl
