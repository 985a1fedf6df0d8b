// The grid methods of the first seed on the paper's grids and on 100^2, 300^2 and 1000^2 grids:
// points per second, with Catmull's mapping as the baseline measured in the same run.
#include <benchmark/benchmark.h>

#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace {

// One piece around the central curve covering the whole grid (thresholds off), as in Figure 8.
void BM_FlattenOnePiece(benchmark::State& state, const char* surface, const char* method) {
  const int nu = static_cast<int>(state.range(0)), nv = static_cast<int>(state.range(1));
  const unfurl::SampledGrid g = unfurl::sample_grid(*unfurl::make_builtin_surface(surface), nu, nv);
  unfurl::FlattenOptions o;
  o.pieces.curves = {{unfurl::InitialCurve::Family::U, nu / 2, 0, -1}};
  o.pieces.auto_cover = false;
  o.pieces.grow = {1e300, 1e300};
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::flatten_grid(g, method, o));
  state.counters["points/s"] = benchmark::Counter(double(nu) * nv, benchmark::Counter::kIsIterationInvariantRate);
}

// The paper's cone has 1281 points (61 x 21), its hemisphere about 300 (17 x 17).
#define UNFURL_GRIDS ->Args({61, 21})->Args({17, 17})->Args({100, 100})->Args({300, 300})->Args({1000, 1000})
BENCHMARK_CAPTURE(BM_FlattenOnePiece, cone_catmull, "cone", "catmull") UNFURL_GRIDS->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlattenOnePiece, cone_revolution, "cone", "revolution")
UNFURL_GRIDS->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlattenOnePiece, cone_geodesic, "cone", "geodesic") UNFURL_GRIDS->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlattenOnePiece, hemisphere_revolution, "hemisphere", "revolution")
UNFURL_GRIDS->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlattenOnePiece, hemisphere_geodesic, "hemisphere", "geodesic")
UNFURL_GRIDS->Unit(benchmark::kMillisecond);

// The whole section 4 method (development + centroid relaxation under the paper's rule) on the
// paper's grids and up to 300 x 300; the per-sweep cost on 1000 x 1000 is BM_RelaxSweep.
BENCHMARK_CAPTURE(BM_FlattenOnePiece, hemisphere_relax, "hemisphere", "relax")
    ->Args({61, 21})
    ->Args({17, 17})
    ->Args({100, 100})
    ->Args({300, 300})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlattenOnePiece, cone_relax, "cone", "relax")
    ->Args({61, 21})
    ->Args({17, 17})
    ->Args({100, 100})
    ->Args({300, 300})
    ->Unit(benchmark::kMillisecond);

// The mesh methods (lscm.h, arap.h) on the same grids, as one piece each (they take no piece
// options), up to 300 x 300: LSCM is one sparse solve of 2 #V unknowns, ARAP iterates from it.
BENCHMARK_CAPTURE(BM_FlattenOnePiece, cone_lscm, "cone", "lscm")
    ->Args({61, 21})
    ->Args({17, 17})
    ->Args({100, 100})
    ->Args({300, 300})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlattenOnePiece, hemisphere_lscm, "hemisphere", "lscm")
    ->Args({61, 21})
    ->Args({17, 17})
    ->Args({100, 100})
    ->Args({300, 300})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_FlattenOnePiece, hemisphere_arap, "hemisphere", "arap")
    ->Args({61, 21})
    ->Args({17, 17})
    ->Args({100, 100})
    ->Args({300, 300})
    ->Unit(benchmark::kMillisecond);

// Automatic cover of the shoe last with a 0.03 threshold, by each rule.
void BM_AutoCover(benchmark::State& state, unfurl::AutoRule rule) {
  const unfurl::SampledGrid g = unfurl::sample_grid(*unfurl::make_builtin_surface("shoe-last"), 81, 41);
  unfurl::FlattenOptions o;
  o.pieces.grow = {0.03, 0.03};
  o.pieces.rule = rule;
  int pieces = 0;
  for (auto _ : state) pieces = unfurl::flatten_grid(g, "geodesic", o).num_pieces;
  state.counters["pieces"] = pieces;
}
BENCHMARK_CAPTURE(BM_AutoCover, largest_piece, unfurl::AutoRule::LargestPiece)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AutoCover, least_kg, unfurl::AutoRule::LeastGeodesicCurvature)->Unit(benchmark::kMillisecond);

}  // namespace
