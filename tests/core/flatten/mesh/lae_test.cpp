// The length-area energy method (lae.h, Azariadis and Sapidis 2005 section 5.1): developable strips
// reach E = 0 and an isometric development from the Tutte disc; the automatic start takes LSCM when
// it is flip-free and lower; the landscape at the paper's a = 0.2 and the shoe last at its 0.5 come
// out with no flipped or degenerate triangle, and so does a scan whose LSCM map folds; the
// hemisphere at a = 0.8, pressed against the fold barrier, still stops converged, its Newton model
// turned exact, at a stationary point of E + B; a trades
// lengths for areas; options out of range and non-discs are refused.
#include "core/flatten/mesh/lae.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/analysis/affine_distortion.h"
#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/energy/flip_free_lbfgs.h"
#include "core/flatten/energy/fold_barrier.h"
#include "core/flatten/energy/length_area_energy.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/mesh/tutte_embedding.h"
#include "core/flatten/registry.h"
#include "core/io/off.h"
#include "core/surface/builtin_surfaces.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

double max_isometric_error(const Flattening& f) {
  const AffineDistortion d = affine_distortion(assembled_mesh(f));
  double e = 0;
  for (Eigen::Index t = 0; t < d.dp.size(); ++t)
    if (d.flag[t] != 2) e = std::max({e, std::abs(d.dp[t] - 1), std::abs(d.dq[t] - 1)});
  return e;
}

int count(const std::vector<Problem>& problems, Problem::Kind kind) {
  long long n = 0;
  for (const Problem& p : problems)
    if (p.kind == kind) n += p.count;
  return static_cast<int>(n);
}

TEST(Lae, DevelopableStripsReachZeroEnergyAndAnIsometryFromTutte) {
  for (const char* name : {"cylinder", "cone"}) {
    const SampledGrid g = sample_grid(*make_builtin_surface(name, {{"sweep", 90}}), 13, 7);
    const LaeOptions o{.start = LaeOptions::Start::Tutte};
    const LaeResult r = lae_solve(open_grid_mesh(g), o);
    ASSERT_EQ(r.start.size(), 1u);
    EXPECT_EQ(r.start[0], "tutte");
    EXPECT_GT(r.energy[0].front(), 1e-3) << name;  // the disc is far from the strip
    EXPECT_LT(r.energy[0].back(), 1e-12) << name;
    EXPECT_TRUE(r.converged) << name;
    EXPECT_EQ(r.held, 0);
    const Flattening f = flatten_lae(g, o);
    ASSERT_EQ(f.charts.size(), 1u);
    EXPECT_EQ(f.charts[0].figures.iterations, r.iterations);  // the chart carries its figures
    EXPECT_TRUE(f.charts[0].figures.converged);
    ASSERT_EQ(f.charts[0].figures.notes.size(), 1u);
    EXPECT_NE(f.charts[0].figures.notes[0].find("from tutte"), std::string::npos);
    EXPECT_LT(max_isometric_error(f), 1e-5) << name;
    EXPECT_TRUE(check_flattening(f).empty()) << name;
  }
}

TEST(Lae, GaussNewtonConvergesQuadraticallyToTheDevelopmentOfTheConeAndCylinder) {
  // Every residual vanishes at the development, where the Gauss-Newton matrix is E's Hessian: the
  // steps become Newton's, and the last ones square the energy's ratio to its start (quadratic
  // convergence), where L-BFGS (superlinear at best) took hundreds of iterations.
  for (const char* name : {"cylinder", "cone"}) {
    const SampledGrid g = sample_grid(*make_builtin_surface(name, {{"sweep", 90}}), 13, 7);
    const LaeResult r = lae_solve(open_grid_mesh(g), {.start = LaeOptions::Start::Tutte});
    const std::vector<double>& e = r.energy[0];
    ASSERT_GE(e.size(), 3u);
    EXPECT_LT(e.back(), 1e-18) << name;
    EXPECT_LT(r.iterations, 40) << name;
    // Somewhere below E / area 1e-6 one step lowers E by a factor of at least 1e4.
    bool fast = false;
    for (size_t k = 0; k + 1 < e.size(); ++k) fast = fast || (e[k] < 1e-6 && e[k + 1] < 1e-4 * e[k]);
    EXPECT_TRUE(fast) << name;
  }
}

TEST(Lae, GaussNewtonReachesTheLbfgsMinimumOrALowerOneWithoutFlips) {
  // The same energy (E plus the fold barrier) from the same Tutte start, minimised by the flip-free
  // L-BFGS that lae used before, run to a tight tolerance.
  struct Case {
    const char* surface;
    int nu, nv;
    double alpha;
  };
  for (const Case& c : {Case{"landscape", 21, 21, 0.2}, Case{"hemisphere", 13, 13, 0.5}}) {
    const TriMesh m = open_grid_mesh(sample_grid(*make_builtin_surface(c.surface), c.nu, c.nv));
    const LaeResult r = lae_solve(m, {.alpha = c.alpha, .start = LaeOptions::Start::Tutte});
    EXPECT_TRUE(r.converged) << c.surface;
    const LengthAreaEnergy E(m, c.alpha);
    const FoldBarrier barrier{E.faces(), E.face_area2()};
    const FlipFreeMinimiserResult l = minimise_flip_free(
        [&E, &barrier](const MatrixX2d& U, MatrixX2d& G) { return E.value_and_gradient(U, G) + barrier.value(U, &G); },
        E.faces(), tutte_embedding(m), {.max_iterations = 100000, .tolerance = 1e-12});
    const double area = E.surface_area();
    const double lbfgs = (E.value(l.U) + barrier.value(l.U)) / area;
    const double gn = (E.value(r.uv) + barrier.value(r.uv)) / area;
    EXPECT_LE(gn, lbfgs * (1 + 1e-6)) << c.surface;
    EXPECT_NEAR(gn, lbfgs, 1e-4 * lbfgs) << c.surface;  // one minimum
    EXPECT_TRUE((signed_double_areas(E.faces(), r.uv).array() > 0).all()) << c.surface;
    EXPECT_LT(r.iterations, l.iterations / 10) << c.surface;
  }
}

TEST(Lae, AutomaticStartTakesLscmWhenFlipFreeAndLower) {
  // LSCM develops the whole cone exactly: E starts at rounding level and no iteration is needed.
  const SampledGrid g = sample_grid(*make_builtin_surface("cone"), 33, 9);
  const LaeResult r = lae_solve(open_grid_mesh(g));
  EXPECT_EQ(r.start[0], "lscm");
  EXPECT_LT(r.energy[0].front(), 1e-15);
  EXPECT_EQ(r.iterations, 0);
  // On a hemisphere, either start reaches the same minimum.
  const TriMesh h = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 13, 13));
  const LaeResult a = lae_solve(h, {.start = LaeOptions::Start::Tutte}),
                  b = lae_solve(h, {.start = LaeOptions::Start::Lscm});
  EXPECT_EQ(b.start[0], "lscm");
  EXPECT_NEAR(a.energy[0].back(), b.energy[0].back(), 1e-4 * b.energy[0].back());
  EXPECT_LT(b.energy[0].back(), 0.5 * b.energy[0].front());
}

TEST(Lae, NoFlipOnTheLandscapeAtThePapersAlphaNorOnTheShoeLast) {
  struct Case {
    const char* surface;
    int nu, nv;
    double alpha;
  };
  for (const Case& c : {Case{"landscape", 41, 41, 0.2}, Case{"shoe-last", 41, 21, 0.5}}) {
    const SampledGrid g = sample_grid(*make_builtin_surface(c.surface), c.nu, c.nv);
    FlattenOptions o;
    o.lae.alpha = c.alpha;
    const Flattening f = flatten_grid(g, "lae", o);
    const std::vector<Problem> p = check_flattening(f);
    EXPECT_EQ(count(p, Problem::Kind::Flipped), 0) << c.surface;
    EXPECT_EQ(count(p, Problem::Kind::Degenerate), 0) << c.surface;
    EXPECT_TRUE(f.converged) << c.surface;
    EXPECT_EQ(summarize_distortion(assembled_mesh(f)).flipped, 0) << c.surface;
  }
}

TEST(Lae, AtAlphaPointTwoTheLandscapeIsTheEnergysOwnMinimum) {
  // No triangle is squeezed under a tenth of its area, so the fold barrier is zero at the result and
  // the gradient of E alone vanishes there (relative to that of the Tutte start).
  const TriMesh m = open_grid_mesh(sample_grid(*make_builtin_surface("landscape"), 31, 31));
  const LaeResult r = lae_solve(m, {.alpha = 0.2});
  EXPECT_EQ(r.held, 0);
  const LengthAreaEnergy E(m, 0.2);
  MatrixX2d G0, G;
  E.value_and_gradient(tutte_embedding(m), G0);
  E.value_and_gradient(r.uv, G);
  EXPECT_LT(G.cwiseAbs().maxCoeff(), 1e-3 * G0.cwiseAbs().maxCoeff());
  EXPECT_LT(r.energy[0].back(), 0.5 * r.energy[0].front());
}

TEST(Lae, NoFlipOnAScanWhoseLscmMapFolds) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  const TriMesh m = read_off(dir + "/three_peaks.off");
  FlattenOptions one;  // LSCM in one piece, as lae makes it (automatic pieces would split the fold away)
  one.charts.mode = AutoPiecesOptions::Mode::One;
  EXPECT_GT(summarize_distortion(assembled_mesh(flatten_mesh(m, "lscm", one))).flipped, 0);  // measured: 30
  FlattenOptions o;
  o.charts.mode = AutoPiecesOptions::Mode::One;
  o.lae.tolerance = 1e-5;  // flips are what this test is about: a short run
  const Flattening f = flatten_mesh(m, "lae", o);
  EXPECT_EQ(count(check_flattening(f), Problem::Kind::Flipped), 0);
  EXPECT_EQ(summarize_distortion(assembled_mesh(f)).flipped, 0);
}

TEST(Lae, PressedAgainstTheFoldBarrierItStopsConvergedFlipFreeAndFarBelowItsStart) {
  // At a = 0.8 the energy's own minimum folds the hemisphere: the result holds triangles at the
  // barrier, and still meets the tolerance (not an iteration limit), with every triangle positive.
  const TriMesh m = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 25, 25));
  const LaeResult r = lae_solve(m, {.alpha = 0.8, .start = LaeOptions::Start::Tutte});
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.iterations, LaeOptions{}.max_iterations);
  EXPECT_GT(r.held, 0);
  const LengthAreaEnergy E(m, 0.8);
  EXPECT_TRUE((signed_double_areas(E.faces(), r.uv).array() > 0).all());
  EXPECT_LT(r.energy[0].back(), 0.5 * r.energy[0].front());
  ASSERT_EQ(r.piece_converged.size(), 1u);
  EXPECT_TRUE(r.piece_converged[0]);
}

TEST(Lae, PressedAgainstTheBarrierTheModelTurnsExactAndStopsAtAStationaryPointOfEPlusB) {
  // The hemisphere at a = 0.8 holds triangles at the barrier: once the steps lower E + B by less
  // than 1e-4 of it, the Newton model is E + B's exact Hessian, and the run ends where the gradient
  // of E + B has all but vanished (relative to the Tutte start's).
  const TriMesh m = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 25, 25));
  const LaeResult r = lae_solve(m, {.alpha = 0.8, .start = LaeOptions::Start::Tutte});
  ASSERT_EQ(r.piece_exact_from.size(), 1u);
  EXPECT_GT(r.piece_exact_from[0], 0);
  EXPECT_LE(r.piece_exact_from[0], r.iterations);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.held, 0);
  const LengthAreaEnergy E(m, 0.8);
  const FoldBarrier B{E.faces(), E.face_area2()};
  MatrixX2d G0, G;
  const MatrixX2d start = tutte_embedding(m);
  E.value_and_gradient(start, G0);
  B.value(start, &G0);
  E.value_and_gradient(r.uv, G);
  B.value(r.uv, &G);
  EXPECT_LT(G.cwiseAbs().maxCoeff(), 1e-4 * G0.cwiseAbs().maxCoeff());
  const Flattening f = flatten_lae(m, {.alpha = 0.8, .start = LaeOptions::Start::Tutte});
  ASSERT_EQ(f.charts.size(), 1u);
  EXPECT_NE(f.charts[0].figures.notes[0].find("exact Hessian from iteration"), std::string::npos);
  // A development needs no exact model: LSCM's start of the cone is already the minimum.
  const LaeResult cone = lae_solve(open_grid_mesh(sample_grid(*make_builtin_surface("cone"), 33, 9)));
  EXPECT_EQ(cone.piece_exact_from[0], -1);
}

TEST(Lae, AlphaTradesLengthsForAreas) {
  const TriMesh m = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 13, 13));
  const MatrixX2d lengths = lae_solve(m, {.alpha = 0.9}).uv, areas = lae_solve(m, {.alpha = 0.1}).uv;
  const LengthAreaEnergy E(m, 0.5);
  EXPECT_LT(E.length_term(lengths), E.length_term(areas));
  EXPECT_GT(E.area_term(lengths), E.area_term(areas));
}

TEST(Lae, OptionsOutOfRangeAndNonDiscsAreRefused) {
  const MethodInfo& info = find_method("lae");
  FlattenOptions o;
  EXPECT_THROW(set_method_option(info, "alpha", "0", o), InvalidInput);
  EXPECT_THROW(set_method_option(info, "alpha", "1.5", o), InvalidInput);
  EXPECT_THROW(set_method_option(info, "alpha", "-0.2", o), InvalidInput);
  set_method_option(info, "alpha", "1", o);
  EXPECT_EQ(o.lae.alpha, 1.0);
  set_method_option(info, "alpha", "0.2", o);
  EXPECT_EQ(o.lae.alpha, 0.2);
  EXPECT_EQ(FlattenOptions{}.lae.alpha, 0.5);  // the paper's default
  EXPECT_THROW(set_method_option(info, "max-iterations", "-1", o), InvalidInput);
  EXPECT_THROW(set_method_option(info, "tolerance", "-1", o), InvalidInput);
  EXPECT_THROW(set_method_option(info, "threshold-left", "0.1", o), InvalidInput);  // not lae's
  const TriMesh strip = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 9, 9));
  EXPECT_THROW(lae_solve(strip, {.alpha = 0}), InvalidInput);
  EXPECT_THROW(lae_solve(strip, {.max_iterations = -1}), InvalidInput);
  EXPECT_THROW(lae_solve(strip, {.tolerance = -1}), InvalidInput);
  // In one piece a non-disc is refused; by default it is cut into automatic pieces instead.
  FlattenOptions one;
  one.charts.mode = AutoPiecesOptions::Mode::One;
  const TriMesh tube = grid_to_mesh(sample_grid(*make_builtin_surface("cylinder"), 17, 5));
  EXPECT_THROW(flatten_mesh(tube, "lae", one), InvalidInput);
  const TriMesh ball = grid_to_mesh(sample_grid(*make_builtin_surface("sphere"), 17, 9));
  EXPECT_THROW(flatten_mesh(ball, "lae", one), InvalidInput);
  const Flattening cut = flatten_mesh(ball, "lae");
  EXPECT_GT(cut.num_pieces, 1);
  EXPECT_TRUE(check_flattening(cut).empty());
}

}  // namespace
}  // namespace unfurl
