// The cost of --match-seams (core/flatten/charts/match_seams.h): a flattening with its seams matched
// against the same flattening without, measured in the same run (bench/run_seam_bench.sh makes the
// table "Seams that match" of bench/README.md from it).
#include <benchmark/benchmark.h>

#include "core/flatten/grid/last_regions.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace {

unfurl::FlattenOptions with_match(bool match) {
  unfurl::FlattenOptions o;
  o.seams.match = match;
  return o;
}

// The shoe last's three regions relaxed (the README's --cut last-regions --method relax), default grid.
void BM_ShoeLastRegions(benchmark::State& state) {
  const auto [nu, nv] = unfurl::builtin_default_grid("shoe-last");
  const unfurl::SampledGrid g = unfurl::sample_grid(*unfurl::make_builtin_surface("shoe-last"), nu, nv);
  const unfurl::FlattenOptions o = with_match(state.range(0) != 0);
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::flatten_last_regions(g, "relax", o));
  state.counters["points"] = double(nu) * nv;
}
BENCHMARK(BM_ShoeLastRegions)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The sphere's automatic pieces, geodesic, on a 33 x 33 grid and a 129 x 129 one.
void BM_SpherePieces(benchmark::State& state) {
  const int n = static_cast<int>(state.range(1));
  const unfurl::SampledGrid g = unfurl::sample_grid(*unfurl::make_builtin_surface("sphere"), n, n);
  const unfurl::FlattenOptions o = with_match(state.range(0) != 0);
  int pieces = 0;
  for (auto _ : state) pieces = unfurl::flatten_grid(g, "geodesic", o).num_pieces;
  state.counters["pieces"] = pieces;
  state.counters["points"] = double(n) * n;
}
BENCHMARK(BM_SpherePieces)->Args({0, 33})->Args({1, 33})->Args({0, 129})->Args({1, 129})->Unit(benchmark::kMillisecond);

}  // namespace
