// ARAP (arap.h): developable meshes (cone and cylinder of planar quads) come out isometric; on a
// hemisphere the energy never increases, the iteration converges, and ARAP trades LSCM's angle
// preservation for lengths and areas; options and non-discs are refused.
#include "core/flatten/mesh/arap.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/analysis/affine_distortion.h"
#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl {
namespace {

double max_isometric_error(const Flattening& f) {
  const AffineDistortion d = affine_distortion(assembled_mesh(f));
  double e = 0;
  for (Eigen::Index t = 0; t < d.dp.size(); ++t)
    if (d.flag[t] != 2) e = std::max({e, std::abs(d.dp[t] - 1), std::abs(d.dq[t] - 1)});
  return e;
}

TEST(Arap, DevelopableMeshesComeOutIsometric) {
  for (const char* name : {"cone", "cylinder"}) {
    const SampledGrid g = sample_grid(*make_builtin_surface(name), 33, 9);
    const Flattening f = flatten_grid(g, "arap");
    EXPECT_EQ(f.method, "arap");
    EXPECT_TRUE(f.converged) << name;
    EXPECT_LT(max_isometric_error(f), 1e-7) << name;
    const ArapResult r = arap_solve(open_grid_mesh(g));
    EXPECT_LT(r.energy.back(), 1e-15) << name;
  }
}

TEST(Arap, EnergyNeverIncreasesAndTradesAnglesForLengthsAgainstLscm) {
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), 33, 33);
  const ArapResult r = arap_solve(open_grid_mesh(g));
  ASSERT_GE(r.energy.size(), 3u);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.energy.size(), static_cast<size_t>(r.iterations) + 1);
  for (size_t k = 1; k < r.energy.size(); ++k) EXPECT_LE(r.energy[k], r.energy[k - 1] * (1 + 1e-12)) << k;
  EXPECT_LT(r.energy.back(), 0.6 * r.energy.front());  // measured: 0.088 -> 0.039
  const DistortionSummary a = summarize_distortion(assembled_mesh(flatten_grid(g, "arap")));
  const DistortionSummary l = summarize_distortion(assembled_mesh(flatten_grid(g, "lscm")));
  EXPECT_EQ(a.flipped, 0);
  EXPECT_LT(a.isometric.mean, l.isometric.mean);  // measured 1.180 against 1.222
  EXPECT_LT(a.area.mean, l.area.mean);            // 1.188 against 1.460
  EXPECT_GT(a.conformal.mean, l.conformal.mean);  // 1.180 against 1.035: LSCM keeps angles better
}

TEST(Arap, NoIterationGivesTheLscmStart) {
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), 17, 17);
  const Flattening a = flatten_grid(g, "arap"), a0 = flatten_arap(g, {.max_iterations = 0});
  const Flattening l = flatten_grid(g, "lscm");
  EXPECT_EQ(a0.iterations, 0);
  const DistortionSummary s0 = summarize_distortion(assembled_mesh(a0)), sl = summarize_distortion(assembled_mesh(l));
  EXPECT_NEAR(s0.conformal.mean, sl.conformal.mean, 1e-12);
  EXPECT_NEAR(s0.isometric.mean, sl.isometric.mean, 1e-12);
  EXPECT_GT(a.iterations, 0);
}

TEST(Arap, BadOptionsAndNonDiscsAreRefused) {
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), 9, 9);
  EXPECT_THROW(flatten_arap(g, {.max_iterations = -1}), InvalidInput);
  EXPECT_THROW(flatten_arap(g, {.max_iterations = 10, .energy_tolerance = -1}), InvalidInput);
  FlattenOptions one;  // --pieces one: the default cuts them into automatic pieces (auto_pieces_test.cpp)
  one.charts.mode = AutoPiecesOptions::Mode::One;
  const TriMesh tube = grid_to_mesh(sample_grid(*make_builtin_surface("cylinder"), 17, 5));
  EXPECT_THROW(flatten_mesh(tube, "arap", one), InvalidInput);
  const TriMesh ball = grid_to_mesh(sample_grid(*make_builtin_surface("sphere"), 17, 9));
  EXPECT_THROW(flatten_mesh(ball, "arap", one), InvalidInput);
}

}  // namespace
}  // namespace unfurl
