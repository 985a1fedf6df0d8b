#include "core/flatten/grid/relax.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/energy/relax_energy.h"
#include "core/flatten/grid/angle_preserver.h"
#include "core/flatten/grid/geodesic.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "support/flat_fit.h"

namespace unfurl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const GrowOptions kWhole{kInf, kInf};

SampledGrid hemisphere(int n, double max_latitude = 60) {
  return sample_grid(*make_builtin_surface("hemisphere", {{"max_latitude", max_latitude}}), n, n);
}

// The centroid development (section 4.1) of the whole grid around the middle u curve.
GridPiece whole_development(const SampledGrid& g) {
  return develop_centroid(g, {InitialCurve::Family::U, g.nu / 2}, QuadMask::all_free(g.nu, g.nv), kWhole);
}

std::vector<Eigen::Vector2d> points(const MatrixX2d& P) {
  std::vector<Eigen::Vector2d> v;
  for (Eigen::Index k = 0; k < P.rows(); ++k) v.emplace_back(P.row(k).transpose());
  return v;
}

bool all_finite(const RelaxResult& r) {
  if (!r.piece.P.allFinite()) return false;
  for (double d : r.dispersion)
    if (!std::isfinite(d)) return false;
  for (double d : r.edge_error)
    if (!std::isfinite(d)) return false;
  return true;
}

RelaxOptions with_update(RelaxOptions::Update u) {
  RelaxOptions o;
  o.update = u;
  return o;
}

RelaxOptions energy_options(double tolerance = 1e-6, int max_iterations = 1000) {
  RelaxOptions o;
  o.relaxation = RelaxOptions::Relaxation::Energy;
  o.energy_tolerance = tolerance;
  o.max_iterations = max_iterations;
  return o;
}

// Cylinder with equal steps along u and v (square grid cells up to the chord approximation).
SampledGrid square_cylinder(int n, double radius = 10, double sweep_deg = 90) {
  const double du = sweep_deg * std::numbers::pi / 180 / (n - 1);
  const double chord = 2 * radius * std::sin(du / 2);
  return sample_grid(*make_cylinder({radius, chord * (n - 1), sweep_deg}), n, n);
}

TEST(RelaxStencil, CandidatesAreTheAnglePreserverPoints) {
  const SampledGrid g = hemisphere(17);
  const GridPiece piece = develop_geodesic(g, {InitialCurve::Family::U, 8}, QuadMask::all_free(17, 17), kWhole);
  const CentroidStencil s = centroid_stencil(g, piece.rect);
  ASSERT_EQ(s.start.size(), size_t(17 * 17 + 1));
  const int nj = piece.rect.nj();
  int checked = 0;
  for (int p : {0, 5, 17 * 8 + 8, 17 * 3 + 16, 17 * 16 + 16}) {
    const int i = p / nj, j = p % nj;
    for (int c = s.start[size_t(p)]; c < s.start[size_t(p) + 1]; ++c) {
      const auto& k = s.cand[size_t(c)];
      const int ea = k.edge / 2, eb = ea + (k.edge % 2 ? 1 : nj);
      ASSERT_TRUE(ea == k.kl || eb == k.kl);
      const int r = ea == k.kl ? eb : ea;
      const int ki = k.kl / nj, kj = k.kl % nj, ri = r / nj, rj = r % nj;
      // Neighbour is a grid neighbour; reference a neighbour of it other than M_ij.
      EXPECT_EQ(std::abs(ki - i) + std::abs(kj - j), 1);
      EXPECT_EQ(std::abs(ri - ki) + std::abs(rj - kj), 1);
      EXPECT_NE(r, p);
      const Eigen::Vector2d Pkl = piece.P.row(k.kl).transpose(), Pr = piece.P.row(r).transpose();
      const Eigen::Vector2d e = (piece.P.row(eb) - piece.P.row(ea)).transpose().normalized();
      const Eigen::Vector2d mine = Pkl + k.x1 * e + k.x2 * Eigen::Vector2d(-e.y(), e.x());
      const Eigen::Vector2d ref =
          angle_preserver(g.point(ri, rj), g.point(ki, kj), g.point(i, j), g.normal(ki, kj), Pr, Pkl);
      EXPECT_LT((mine - ref).norm(), 1e-12 * 100);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4 + 7 + 12 + 7 + 4);
}

TEST(RelaxStencil, CountsTwelveCandidatesInsideAndFewerAtTheBorder) {
  const SampledGrid g = hemisphere(9);
  const CentroidStencil s = centroid_stencil(g, {0, 8, 0, 8});
  auto count = [&](int i, int j) { return s.start[size_t(i * 9 + j) + 1] - s.start[size_t(i * 9 + j)]; };
  EXPECT_EQ(count(4, 4), 12);  // all four neighbours, three angles each
  EXPECT_EQ(count(1, 4), 11);  // neighbour on the border has no reference beyond it
  EXPECT_EQ(count(0, 4), 7);   // border point: 3 + 2 + 2
  EXPECT_EQ(count(0, 0), 4);   // corner: 2 + 2
  EXPECT_EQ(count(1, 1), 10);
}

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

TEST(RelaxCentroid, JacobiStopsInBoundedIterationsUnderThePapersRule) {
  // Paper: 6 iterations around the meridian, about 16 around the equator (section 4.3).
  for (int n : {17, 33}) {
    const SampledGrid g = hemisphere(n);
    const SampledGrid gt = transpose_grid(g);
    for (const SampledGrid* gg : {&g, &gt}) {
      const GridPiece dev = whole_development(*gg);
      const RelaxResult r = relax_piece(*gg, dev);
      EXPECT_TRUE(all_finite(r));
      EXPECT_GE(r.piece.iterations, 2);
      EXPECT_LE(r.piece.iterations, 40) << n;
      EXPECT_LT(r.dispersion[size_t(r.best_iteration)], 0.7 * r.dispersion.front()) << n;
      EXPECT_LT(piece_edge_error(*gg, r.piece), piece_edge_error(*gg, dev)) << n;
      EXPECT_EQ(summarize_distortion(piece_mesh(*gg, r.piece)).flipped, 0);
      if (r.piece.converged) {
        const size_t m = size_t(r.piece.iterations);
        EXPECT_LT(std::abs(r.dispersion[m - 1] - r.dispersion[m - 2]), 1e-3 * r.dispersion[m - 1]);
      }
    }
  }
}

TEST(RelaxCentroid, JacobiDivergesAroundTheEquatorOn33x33AndKeepsTheBestIterate) {
  const SampledGrid g = transpose_grid(hemisphere(33));
  const GridPiece dev = whole_development(g);
  const RelaxResult r = relax_piece(g, dev);
  EXPECT_TRUE(r.diverged);
  EXPECT_FALSE(r.piece.converged);
  ASSERT_FALSE(r.piece.notes.empty());
  EXPECT_NE(r.piece.notes.back().find("diverged at iteration"), std::string::npos);
  EXPECT_TRUE(all_finite(r));
  const double best = *std::min_element(r.dispersion.begin(), r.dispersion.end());
  EXPECT_EQ(r.dispersion[size_t(r.best_iteration)], best);
  EXPECT_LT(r.best_iteration, r.piece.iterations);
  EXPECT_NEAR(mean_dispersion(g, r.piece), best, 1e-12 * best);
}

TEST(RelaxCentroid, JacobiAmplifiesTheCheckerboardByFourThirds) {
  // Linearised at an exact development on a square grid, one Jacobi sweep maps the checkerboard
  // perturbation eps (-1)^(i+j) v to -4/3 of itself at points with all twelve candidates: the paper's
  // update has no stable fixed point. (Damped with omega < 6/7 turns -4/3 into 1 - 7 omega / 3.)
  const SampledGrid g = square_cylinder(17);
  const GridPiece dev = whole_development(g);
  ASSERT_LT(mean_dispersion(g, dev), 1e-24);
  const CentroidStencil s = centroid_stencil(g, dev.rect);
  const double eps = 1e-7;
  const Eigen::Vector2d v(1, 0.5);
  MatrixX2d P = dev.P, Q(P.rows(), 2), Qd(P.rows(), 2);
  for (int i = 0; i < 17; ++i)
    for (int j = 0; j < 17; ++j) P.row(dev.local(i, j)) += ((i + j) % 2 ? -eps : eps) * v.transpose();
  centroid_sweep(s, P, Q);
  centroid_sweep(s, P, Qd, 0.5);
  for (int i = 2; i <= 14; ++i)
    for (int j = 2; j <= 14; ++j) {
      const Eigen::Vector2d before = (P.row(dev.local(i, j)) - dev.P.row(dev.local(i, j))).transpose();
      const Eigen::Vector2d after = (Q.row(dev.local(i, j)) - dev.P.row(dev.local(i, j))).transpose();
      const Eigen::Vector2d damped = (Qd.row(dev.local(i, j)) - dev.P.row(dev.local(i, j))).transpose();
      EXPECT_LT((after + 4.0 / 3.0 * before).norm(), 1e-4 * eps) << i << " " << j;
      EXPECT_LT((damped - (1 - 7.0 / 6.0) * before).norm(), 1e-4 * eps) << i << " " << j;
    }
}

TEST(RelaxCentroid, DampedAndGaussSeidelStopByThePapersRule) {
  int gs_converged = 0;
  for (int n : {17, 33}) {
    const SampledGrid g = hemisphere(n);
    const SampledGrid gt = transpose_grid(g);
    for (const SampledGrid* gg : {&g, &gt}) {
      const GridPiece dev = whole_development(*gg);
      const RelaxResult d = relax_piece(*gg, dev, with_update(RelaxOptions::Update::Damped));
      EXPECT_TRUE(d.piece.converged) << n;
      EXPECT_FALSE(d.diverged);
      EXPECT_LE(d.piece.iterations, 100);
      EXPECT_LT(d.dispersion.back(), 0.7 * d.dispersion.front());
      const RelaxResult s = relax_piece(*gg, dev, with_update(RelaxOptions::Update::GaussSeidel));
      EXPECT_TRUE(all_finite(s));
      EXPECT_LE(s.piece.iterations, 40);
      EXPECT_LT(mean_dispersion(*gg, s.piece), 0.7 * s.dispersion.front());
      // Gauss-Seidel moves fast: it can pass its dispersion minimum between two checks of the rule,
      // then rises and is stopped as diverged with the minimum kept (17x17 around the meridian).
      EXPECT_NE(s.piece.converged, s.diverged);
      if (s.diverged) {
        EXPECT_EQ(s.dispersion[size_t(s.best_iteration)], *std::min_element(s.dispersion.begin(), s.dispersion.end()));
      }
      gs_converged += s.piece.converged ? 1 : 0;
    }
  }
  EXPECT_GE(gs_converged, 3);
}

TEST(RelaxCentroid, IteratingPastThePapersStopMakesEdgeLengthsWorse) {
  // No update rule has a stable fixed point: run without stopping rule and divergence test, the
  // dispersion and the edge-length error pass a minimum near the paper's stop and then grow.
  const SampledGrid g = hemisphere(17);
  const GridPiece dev = whole_development(g);
  for (auto rule : {RelaxOptions::Update::Jacobi, RelaxOptions::Update::Damped, RelaxOptions::Update::GaussSeidel}) {
    const RelaxResult paper = relax_piece(g, dev, with_update(rule));
    RelaxOptions o = with_update(rule);
    o.variation_threshold = 0;
    o.divergence_factor = kInf;
    o.divergence_patience = 0;
    o.max_iterations = 200;
    const RelaxResult r = relax_piece(g, dev, o);
    EXPECT_FALSE(r.piece.converged);
    EXPECT_EQ(r.piece.iterations, 200);
    const double dmin = *std::min_element(r.dispersion.begin(), r.dispersion.end());
    EXPECT_GT(r.dispersion.back(), 1.5 * dmin) << int(rule);
    const double paper_edge = summarize_distortion(piece_mesh(g, paper.piece)).edge_length_error.mean;
    const double late_edge = summarize_distortion(piece_mesh(g, r.piece)).edge_length_error.mean;
    EXPECT_GT(late_edge, 1.3 * paper_edge) << int(rule);
  }
}

TEST(RelaxCentroid, DivergenceOnARunawayJacobiReturnsTheBestIterate) {
  const SampledGrid g = hemisphere(17, 85);
  const GridPiece dev = whole_development(g);
  RelaxOptions o;
  o.variation_threshold = 0;  // never stop by the paper's rule
  o.divergence_patience = 0;  // only the factor test
  o.max_iterations = 1000;
  const RelaxResult r = relax_piece(g, dev, o);
  EXPECT_TRUE(r.diverged);
  EXPECT_FALSE(r.piece.converged);
  EXPECT_TRUE(all_finite(r));
  EXPECT_GT(r.dispersion.back(), 2 * r.dispersion[size_t(r.best_iteration)]);
  EXPECT_NEAR(mean_dispersion(g, r.piece), r.dispersion[size_t(r.best_iteration)], 1e-12 * r.dispersion.front());
}

TEST(RelaxEnergy, NeverIncreasesAndConverges) {
  for (double lat : {60.0, 85.0}) {
    const SampledGrid g = hemisphere(33, lat);
    const GridPiece dev = whole_development(g);
    const RelaxResult r = relax_piece(g, dev, energy_options(1e-8, 2000));
    EXPECT_TRUE(r.piece.converged) << lat;
    EXPECT_FALSE(r.diverged);
    ASSERT_EQ(r.energy.size(), size_t(r.piece.iterations) + 1);
    for (size_t k = 1; k < r.energy.size(); ++k) EXPECT_LE(r.energy[k], r.energy[k - 1] * (1 + 1e-12)) << k;
    EXPECT_LT(r.energy.back(), 0.2 * r.energy.front());
    EXPECT_NEAR(relax_energy(g, r.piece), r.energy.back(), 1e-12 * r.energy.back());
    EXPECT_LE(r.piece.iterations, 200);
  }
}

TEST(RelaxEnergy, LowersDistortionBelowTheGeodesicDevelopment) {
  for (double lat : {60.0, 85.0})
    for (int n : {17, 33}) {
      const SampledGrid g = hemisphere(n, lat);
      const SampledGrid gt = transpose_grid(g);
      for (const SampledGrid* gg : {&g, &gt}) {
        const GridPiece geo =
            develop_geodesic(*gg, {InitialCurve::Family::U, gg->nu / 2}, QuadMask::all_free(n, n), kWhole);
        const RelaxResult r = relax_piece(*gg, geo, energy_options());
        ASSERT_TRUE(r.piece.converged);
        const DistortionSummary a = summarize_distortion(piece_mesh(*gg, geo));
        const DistortionSummary b = summarize_distortion(piece_mesh(*gg, r.piece));
        EXPECT_LT(b.conformal.mean, a.conformal.mean) << lat << " " << n;
        EXPECT_LT(b.area.mean, a.area.mean) << lat << " " << n;
        EXPECT_LT(b.edge_length_error.mean, a.edge_length_error.mean) << lat << " " << n;
        EXPECT_EQ(b.flipped, 0);
      }
    }
}

TEST(RelaxEnergy, MeridianAndEquatorStartsReachTheSameFlattening) {
  // The paper finds the relaxed flattenings "almost the same" (section 4.3). With the energy they are
  // the same minimiser up to a rigid motion: compared on the grid's own indices after the best rigid
  // fit, the gap shrinks like sqrt(tolerance) (E - E* ~ |P - P*|^2 near a minimum), 1000x for 1e6x.
  for (double lat : {60.0, 85.0}) {
    const SampledGrid g = hemisphere(17, lat);
    const SampledGrid gt = transpose_grid(g);
    const GridPiece dm = whole_development(g), de = whole_development(gt);
    std::vector<double> gap;
    for (double tol : {1e-8, 1e-14}) {
      const RelaxResult m = relax_piece(g, dm, energy_options(tol, 5000));
      const RelaxResult e = relax_piece(gt, de, energy_options(tol, 5000));
      ASSERT_TRUE(m.piece.converged && e.piece.converged);
      const GridPiece eg = transpose_piece(e.piece);
      ASSERT_EQ(eg.rect.i0, m.piece.rect.i0);
      gap.push_back(test::rigid_rms(points(m.piece.P), points(eg.P)));
      if (tol < 1e-12) {
        EXPECT_NEAR(m.energy.back(), e.energy.back(), 1e-12 * m.energy.back());
      }
    }
    EXPECT_GT(gap[0] / gap[1], 100) << lat;
    EXPECT_LT(gap[1], 2e-6) << lat;  // mm, on a radius of 50 mm
    // The centroid relaxation does not reach a common flattening: millimetres apart.
    const RelaxResult mc = relax_piece(g, dm);
    const RelaxResult ec = relax_piece(gt, de);
    EXPECT_GT(test::rigid_rms(points(mc.piece.P), points(transpose_piece(ec.piece).P)), 1.0) << lat;
  }
}

TEST(RelaxEnergy, DevelopableSurfacesStayDeveloped) {
  const SampledGrid cyl = sample_grid(*make_cylinder({25, 40, 120}), 17, 9);
  const RelaxResult c = relax_piece(cyl, whole_development(cyl), energy_options());
  EXPECT_TRUE(c.piece.converged);
  EXPECT_LT(c.energy.front(), 1e-20);
  EXPECT_LT(piece_edge_error(cyl, c.piece), 1e-12);
  // Cone: relaxing the section 4.1 development lands on the geodesic one to chord order.
  std::vector<double> gap;
  for (int n : {17, 33}) {
    const SampledGrid g = sample_grid(*make_cone({100, 30, 0.1, 120}), n, n);
    const RelaxResult r = relax_piece(g, whole_development(g), energy_options(1e-10, 2000));
    const GridPiece geo = develop_geodesic(g, {InitialCurve::Family::U, n / 2}, QuadMask::all_free(n, n), kWhole);
    gap.push_back(test::rigid_rms(points(r.piece.P), points(geo.P)));
  }
  EXPECT_GT(test::convergence_order(gap[0], gap[1]), 1.8);
}

// Dsp per point and per curve: their means are the piece's Dsp; the curves far from the initial one
// carry more of it on a sphere (the angle constraints conflict more as the piece grows); the
// cylinder's are zero; develop_relax records the per-curve values of the piece it returns.
TEST(RelaxDispersion, PerPointAndPerCurveAverageToThePiecesDispersion) {
  const SampledGrid g = hemisphere(17, 60);
  const GridPiece p = whole_development(g);
  const Eigen::VectorXd d = point_dispersion(g, p);
  ASSERT_EQ(d.size(), p.P.rows());
  EXPECT_NEAR(d.mean(), mean_dispersion(g, p), 1e-15);
  EXPECT_GE(d.minCoeff(), 0);
  const std::vector<double> c = curve_dispersion(g, p);
  ASSERT_EQ(c.size(), static_cast<size_t>(p.rect.ni()));
  double mean = 0;
  for (double v : c) mean += v / static_cast<double>(c.size());
  EXPECT_NEAR(mean, mean_dispersion(g, p), 1e-15);
  EXPECT_GT(c.front(), c[c.size() / 2]);
  EXPECT_GT(c.back(), c[c.size() / 2]);
  const SampledGrid cyl = sample_grid(*make_cylinder({}), 17, 9);
  for (double v : curve_dispersion(cyl, whole_development(cyl))) EXPECT_NEAR(v, 0, 1e-18);
  const GridPiece r = develop_relax(g, {InitialCurve::Family::U, 8}, QuadMask::all_free(g.nu, g.nv), kWhole);
  EXPECT_EQ(r.curve_dispersion, curve_dispersion(g, r));
}

TEST(RelaxPieceMesh, EdgeErrorIsTheSummaryFigure) {
  const SampledGrid g = hemisphere(17, 90);
  const GridPiece p = whole_development(g);
  EXPECT_NEAR(piece_edge_error(g, p), summarize_distortion(piece_mesh(g, p)).edge_length_error.mean, 1e-14);
}

TEST(RelaxPieceMesh, HasTheTwoGridTrianglesPerQuadLessCollapsedOnes) {
  const SampledGrid g = hemisphere(9);
  const GridPiece p = whole_development(g);
  const TriMesh m = piece_mesh(g, p);
  EXPECT_EQ(m.num_faces(), grid_triangle_count(9, 9));
  EXPECT_EQ(m.num_vertices(), 81);
  EXPECT_TRUE(m.has_uv());
  // {M_i-1j-1, M_ij-1, M_i-1j} first.
  EXPECT_EQ(m.F(0, 0), p.local(0, 0));
  EXPECT_EQ(m.F(0, 1), p.local(1, 0));
  EXPECT_EQ(m.F(0, 2), p.local(0, 1));
  const SampledGrid pole = hemisphere(9, 90);
  const TriMesh mp = piece_mesh(pole, whole_development(pole));
  EXPECT_EQ(mp.num_faces(), grid_triangle_count(9, 9) - 2 * 8);  // one triangle per quad at each pole
}

}  // namespace
}  // namespace unfurl
