// Sampling built-in surfaces and building meshes from grids: points per second.
#include <benchmark/benchmark.h>

#include "core/flatten/grid/catmull.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"

namespace {

void BM_SampleGrid(benchmark::State& state, const char* surface) {
  const int n = static_cast<int>(state.range(0));
  const unfurl::SurfacePtr s = unfurl::make_builtin_surface(surface);
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::sample_grid(*s, n, n));
  state.counters["points/s"] = benchmark::Counter(double(n) * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_SampleGrid, cone, "cone")->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SampleGrid, shoe_last, "shoe-last")->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_Catmull(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const unfurl::SampledGrid g = unfurl::sample_grid(*unfurl::make_builtin_surface("hemisphere"), n, n);
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::flatten_catmull(g));
  state.counters["points/s"] = benchmark::Counter(double(n) * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Catmull)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
