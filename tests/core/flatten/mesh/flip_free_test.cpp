// The flip-free method (flip_free.h): a planar disc maps to itself up to a rigid motion with
// E = 4 area, developable strips develop isometrically, and the meshes built to break it (needles,
// a sharp cone tip, a deep cap, CGAL's three peaks and the mannequin on which ARAP folds) come out
// with no flipped triangle, finite, converged, E falling at every step; non-discs are refused.
#include "core/flatten/mesh/flip_free.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "core/analysis/affine_distortion.h"
#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/energy/symmetric_dirichlet.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/registry.h"
#include "core/io/off.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

double doubled_area(const MatrixX2d& uv, const TriMesh& m, int f) {
  const Eigen::Vector2d e = uv.row(m.F(f, 1)) - uv.row(m.F(f, 0)), g = uv.row(m.F(f, 2)) - uv.row(m.F(f, 0));
  return e.x() * g.y() - e.y() * g.x();
}

// Everything the method promises about a result on `m`.
void expect_flip_free(const TriMesh& m, const FlipFreeResult& r, const std::string& name) {
  ASSERT_EQ(r.uv.rows(), m.V.rows()) << name;
  EXPECT_TRUE(r.uv.allFinite()) << name;
  EXPECT_TRUE(r.converged) << name;
  int flipped = 0;
  for (int f = 0; f < m.num_faces(); ++f) flipped += !(doubled_area(r.uv, m, f) > 0);
  EXPECT_EQ(flipped, 0) << name;
  ASSERT_EQ(r.energy.size(), static_cast<size_t>(r.iterations) + 1) << name;
  for (size_t k = 1; k < r.energy.size(); ++k) EXPECT_LT(r.energy[k], r.energy[k - 1]) << name << " step " << k;
  EXPECT_GE(r.energy.back(), 4.0) << name;
  EXPECT_TRUE(std::isfinite(r.energy.back())) << name;
}

double max_isometric_error(const Flattening& f) {
  const AffineDistortion d = affine_distortion(assembled_mesh(f));
  double e = 0;
  for (Eigen::Index t = 0; t < d.dp.size(); ++t)
    if (d.flag[t] != 2) e = std::max({e, std::abs(d.dp[t] - 1), std::abs(d.dq[t] - 1)});
  return e;
}

TEST(FlipFree, APlanarDiscMapsToItselfUpToARigidMotionWithEnergyFourTimesItsArea) {
  TriMesh m = test::grid_disc(6);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> jitter(-0.04, 0.04);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    m.V.row(v) = 20.0 * m.V.row(v) + Eigen::RowVector3d(jitter(rng), jitter(rng), 0);  // mm, irregular
  }
  const FlipFreeResult r = flip_free_solve(m);
  expect_flip_free(m, r, "planar");
  EXPECT_NEAR(r.energy.back(), 4.0, 1e-9);
  // Rigid: every pair of vertices keeps its distance (a rotation and a translation, no reflection).
  for (Eigen::Index a = 0; a < m.V.rows(); a += 5)
    for (Eigen::Index b = a + 1; b < m.V.rows(); b += 3)
      EXPECT_NEAR((r.uv.row(a) - r.uv.row(b)).norm(), (m.V.row(a) - m.V.row(b)).norm(), 1e-6) << a << " " << b;
}

TEST(FlipFree, DevelopableStripsComeOutIsometric) {
  for (const char* name : {"cylinder", "cone"}) {
    const SampledGrid g = sample_grid(*make_builtin_surface(name), 33, 9);
    const Flattening f = flatten_grid(g, "flipfree");
    EXPECT_EQ(f.method, "flipfree");
    EXPECT_TRUE(f.converged) << name;
    EXPECT_GT(f.iterations, 0) << name;
    EXPECT_LT(max_isometric_error(f), 1e-6) << name;
    EXPECT_TRUE(f.uv_scale_is_physical);
    const FlipFreeResult r = flip_free_solve(open_grid_mesh(g));
    EXPECT_NEAR(r.energy.back(), 4.0, 1e-10) << name;
  }
}

TEST(FlipFree, NeedlesAConeTipAndADeepCapDoNotFlip) {
  // Needles: a sphere cap sampled 97 x 4, triangles about 30 times longer than wide.
  const SampledGrid cap = sample_grid(*make_builtin_surface("hemisphere"), 97, 4);
  const TriMesh needles = open_grid_mesh(cap);
  expect_flip_free(needles, flip_free_solve(needles), "needles");
  // A sharp cone tip: total angle 2 pi sin(8 deg) = 0.28 pi around the apex.
  const TriMesh tip = test::cone_disc(8 * std::numbers::pi / 180, 12, 48);
  const FlipFreeResult rt = flip_free_solve(tip);
  expect_flip_free(tip, rt, "cone tip");
  // A deep cap: the hemisphere to its equator, finely sampled.
  const TriMesh deep = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 33, 33));
  expect_flip_free(deep, flip_free_solve(deep), "hemisphere");
  // Through the registry, the result checks itself and finds nothing flipped or degenerate.
  for (const Problem& p : check_flattening(flatten_mesh(tip, "flipfree"))) {
    EXPECT_NE(p.kind, Problem::Kind::Flipped) << p.text();
    EXPECT_NE(p.kind, Problem::Kind::Degenerate) << p.text();
    EXPECT_NE(p.kind, Problem::Kind::NonFinite) << p.text();
  }
}

TEST(FlipFree, CgalScansThatFoldUnderLscmOrArapDoNot) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  // ARAP folds 2720 triangles of the mannequin (13k vertices); a looser tolerance keeps this short.
  for (const auto& [name, tolerance] : {std::pair{"three_peaks.off", 1e-6}, {"mannequin-devil.off", 1e-4}}) {
    const TriMesh m = read_off(dir + "/" + name);
    FlattenOptions opts;
    opts.flipfree.energy_tolerance = tolerance;
    const Flattening f = flatten_mesh(m, "flipfree", opts);
    const DistortionSummary d = summarize_distortion(assembled_mesh(f));
    EXPECT_EQ(d.flipped, 0) << name;
    EXPECT_EQ(d.degenerate, 0) << name;
    EXPECT_TRUE(f.converged) << name;
    // Scale-aware: the flat area is close to the surface's (measured 1.02 and 1.10: the energy
    // resists compression more than stretch).
    EXPECT_GT(d.area_flat / d.area3d, 0.95) << name;
    EXPECT_LT(d.area_flat / d.area3d, 1.2) << name;
    for (const Problem& p : check_flattening(f)) EXPECT_NE(p.kind, Problem::Kind::Flipped) << name << ": " << p.text();
  }
}

TEST(FlipFree, NoIterationGivesTheTutteStartAtTheSizeTheEnergyPrefers) {
  const TriMesh m = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 17, 17));
  const FlipFreeResult r = flip_free_solve(m, {.max_iterations = 0});
  EXPECT_EQ(r.iterations, 0);
  const MatrixX2d tutte = tutte_embedding(m);
  const double s = r.uv(1, 0) / tutte(1, 0);
  EXPECT_LT((r.uv - s * tutte).cwiseAbs().maxCoeff(), 1e-12 * r.uv.cwiseAbs().maxCoeff());
  // E(t U) = t^2 a + b / t^2 is least at t = 1 for the scaled start.
  const SymmetricDirichletEnergy energy(m);
  const double e = energy.value(r.uv);
  EXPECT_NEAR(e / energy.surface_area(), r.energy.front(), 1e-12 * e);
  EXPECT_LT(e, energy.value(1.01 * r.uv));
  EXPECT_LT(e, energy.value(0.99 * r.uv));
  EXPECT_NEAR(energy.best_scale(r.uv), 1.0, 1e-12);
  EXPECT_GT(flip_free_solve(m).iterations, 0);
}

TEST(FlipFree, BadOptionsAndNonDiscsAreRefused) {
  const TriMesh disc = test::grid_disc(3);
  EXPECT_THROW(flip_free_solve(disc, {.max_iterations = -1}), InvalidInput);
  EXPECT_THROW(flip_free_solve(disc, {.energy_tolerance = -1}), InvalidInput);
  // In one piece a non-disc is refused; by default it is cut into automatic pieces instead.
  FlattenOptions one;
  one.charts.mode = AutoPiecesOptions::Mode::One;
  const TriMesh tube = grid_to_mesh(sample_grid(*make_builtin_surface("cylinder"), 17, 5));
  EXPECT_THROW(flatten_mesh(tube, "flipfree", one), InvalidInput);
  const TriMesh ball = grid_to_mesh(sample_grid(*make_builtin_surface("sphere"), 17, 9));
  EXPECT_THROW(flatten_mesh(ball, "flipfree", one), InvalidInput);
  const Flattening cut = flatten_mesh(ball, "flipfree");
  EXPECT_GT(cut.num_pieces, 1);
  EXPECT_TRUE(check_flattening(cut).empty());
  EXPECT_THROW(flip_free_solve(test::two_components()), InvalidInput);
  try {
    flip_free_solve(tube);
    FAIL() << "a tube was flattened";
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos);
    EXPECT_NE(what.find("flipfree"), std::string::npos) << what;
    EXPECT_NE(what.find("boundary loops"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace unfurl
