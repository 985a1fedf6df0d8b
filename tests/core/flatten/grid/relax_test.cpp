#include "core/flatten/grid/relax.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/flatten/energy/relax_energy.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/relax_fixtures.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "support/flat_fit.h"

namespace unfurl {
namespace {

using test::all_finite;
using test::centroid_options;
using test::energy_options;
using test::hemisphere;
using test::kInf;
using test::kWhole;
using test::points;
using test::whole_development;
using test::with_update;

// Cylinder with equal steps along u and v (square grid cells up to the chord approximation).
SampledGrid square_cylinder(int n, double radius = 10, double sweep_deg = 90) {
  const double du = sweep_deg * std::numbers::pi / 180 / (n - 1);
  const double chord = 2 * radius * std::sin(du / 2);
  return sample_grid(*make_cylinder({radius, chord * (n - 1), sweep_deg}), n, n);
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
  const RelaxResult r = relax_piece(g, dev, centroid_options());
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
  RelaxOptions o = centroid_options();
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
    const RelaxResult mc = relax_piece(g, dm, centroid_options());
    const RelaxResult ec = relax_piece(gt, de, centroid_options());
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

}  // namespace
}  // namespace unfurl
