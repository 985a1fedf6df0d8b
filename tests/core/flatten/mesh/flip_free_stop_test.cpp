// flipfree's stopping rule (flip_free.h, FlipFreeOptions::energy_tolerance): the default run stops
// where the energy still to lose is at most the tolerance's share of the excess over an isometry,
// checked against the same run carried on until no step lowers E (tolerance 0), on a smooth cap,
// needles, a sharp cone tip, and CGAL's three_peaks, corner_with_sharp_edge and blob. The last three
// and the cone have slow stretches after fast steps: on corner_with_sharp_edge the estimate alone
// (without the step's own decrease) stops with 0.9 % of the excess left, on the cone tip one calm step
// (without the second) with 1.01 times the tolerance's share. The default stops earlier than the run to
// the end; the tolerance 0 runs until no step lowers E.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/flatten/mesh/flip_free.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/io/off.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

// The default stop against the run to the end (tolerance 0): converged, fewer steps, and the energy
// (per unit area) left to lose at most the tolerance's share of the excess over 4.
void expect_stop_within_tolerance(const TriMesh& m, const std::string& name) {
  const FlipFreeOptions defaults;
  const FlipFreeResult stop = flip_free_solve(m);
  const FlipFreeResult end = flip_free_solve(m, {.energy_tolerance = 0});
  ASSERT_TRUE(stop.converged) << name;
  ASSERT_TRUE(end.converged) << name;
  EXPECT_LT(stop.iterations, end.iterations) << name;
  const double e = stop.energy.back(), e_min = end.energy.back();
  EXPECT_GT(e_min, 4.0 + 1e-3) << name << ": not developable, so the excess is not round-off";
  EXPECT_GE(e, e_min) << name;
  EXPECT_LE(e - e_min, defaults.energy_tolerance * (e - 4))
      << name << ": stopped at " << stop.iterations << " of " << end.iterations << " steps";
}

TEST(FlipFreeStop, TheDefaultStopsWithinItsToleranceOfTheMinimumOnCurvedDiscs) {
  expect_stop_within_tolerance(open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 33, 33)), "hemisphere");
  expect_stop_within_tolerance(open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 97, 4)), "needles");
  expect_stop_within_tolerance(test::cone_disc(8 * std::numbers::pi / 180, 12, 48), "cone tip");
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  for (const char* name : {"three_peaks.off", "corner_with_sharp_edge.off", "blob.off"})
    expect_stop_within_tolerance(read_off(dir + "/" + name), name);
}

TEST(FlipFreeStop, ToleranceZeroRunsUntilNoStepLowersTheEnergy) {
  const TriMesh m = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 17, 17));
  const FlipFreeResult r = flip_free_solve(m, {.energy_tolerance = 0});
  ASSERT_TRUE(r.converged);
  // One more step from where it stopped lowers nothing: its last steps are at round-off.
  const FlipFreeResult more = flip_free_solve(m, {.max_iterations = r.iterations + 1, .energy_tolerance = 0});
  EXPECT_EQ(more.iterations, r.iterations);
  ASSERT_GE(r.energy.size(), 2u);
  EXPECT_LE(r.energy[r.energy.size() - 2] - r.energy.back(), 1e-9 * r.energy.back());
}

}  // namespace
}  // namespace unfurl
