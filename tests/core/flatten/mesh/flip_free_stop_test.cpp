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
#include "support/test_paths.h"

namespace unfurl {
namespace {

// A cone of half-angle `half_angle` around the z axis, apex at the origin, slant length 1, as a disc.
TriMesh cone(double half_angle, int rings, int segments) {
  TriMesh m;
  m.V.resize(1 + rings * segments, 3);
  m.V.row(0).setZero();
  for (int r = 1; r <= rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      const double s = static_cast<double>(r) / rings, a = 2 * std::numbers::pi * k / segments;
      m.V.row(1 + (r - 1) * segments + k) << s * std::sin(half_angle) * std::cos(a),
          s * std::sin(half_angle) * std::sin(a), s * std::cos(half_angle);
    }
  }
  auto id = [&](int r, int k) { return r == 0 ? 0 : 1 + (r - 1) * segments + (k % segments); };
  std::vector<Eigen::RowVector3i> F;
  for (int k = 0; k < segments; ++k) F.emplace_back(0, id(1, k), id(1, k + 1));
  for (int r = 1; r < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      F.emplace_back(id(r, k), id(r + 1, k), id(r + 1, k + 1));
      F.emplace_back(id(r, k), id(r + 1, k + 1), id(r, k + 1));
    }
  }
  m.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t f = 0; f < F.size(); ++f) m.F.row(static_cast<Eigen::Index>(f)) = F[f];
  return m;
}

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
  expect_stop_within_tolerance(cone(8 * std::numbers::pi / 180, 12, 48), "cone tip");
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
