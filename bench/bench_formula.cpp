// Formula surfaces against the built-ins they equal (issue 16): sampling with exact derivatives, the
// built-in and its formula in the same run, so the ratio holds on any machine. Table "Formula
// surfaces" of bench/README.md, from bench/run_formula_bench.sh.
#include <benchmark/benchmark.h>

#include "core/surface/builtin_surfaces.h"
#include "core/surface/formula/formula_surface.h"
#include "core/surface/sampled_grid.h"
#include "derivative_sweep.h"

namespace {

using unfurl::SurfacePtr;

// The built-in surfaces at their default parameters, written as formulas (the same samples:
// FormulaSurface.TheBuiltIn*WrittenAsAFormulaIsTheSameSurface).
const char* formula_of(const std::string& builtin) {
  if (builtin == "cone")
    return "H = 100; a = 30*pi/180; x = v*sin(a)*cos(u); y = v*sin(a)*sin(u); z = H - v*cos(a);"
           "domain = 0:2*pi, 0.1*H/cos(a):H/cos(a)";
  if (builtin == "torus")
    return "R = 60; r = 20; x = (R + r*cos(v))*cos(u); y = (R + r*cos(v))*sin(u); z = r*sin(v);"
           "domain = 0:2*pi, 0:2*pi";
  return "R = 50; x = R*cos(v)*cos(u); y = R*cos(v)*sin(u); z = R*sin(v); domain = 0:2*pi, -pi/2:pi/2";
}

SurfacePtr make(const std::string& builtin, bool formula) {
  if (!formula) return unfurl::make_builtin_surface(builtin);
  return unfurl::make_formula_surface(unfurl::parse_surface_formula(formula_of(builtin), "bench"));
}

// x and its first and second derivatives at n x n points: the evaluation alone.
void BM_Derivatives(benchmark::State& state, const char* surface, bool formula) {
  const int n = static_cast<int>(state.range(0));
  const SurfacePtr s = make(surface, formula);
  unfurl::bench::derivative_sweep(state, *s, n);
}
BENCHMARK_CAPTURE(BM_Derivatives, cone_builtin, "cone", false)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Derivatives, cone_formula, "cone", true)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Derivatives, torus_builtin, "torus", false)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Derivatives, torus_formula, "torus", true)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Derivatives, sphere_builtin, "sphere", false)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Derivatives, sphere_formula, "sphere", true)->Arg(300)->Unit(benchmark::kMillisecond);

// sample_grid: positions, normals and the weld of coincident samples, as every command samples.
void BM_SampleGrid(benchmark::State& state, const char* surface, bool formula) {
  const int n = static_cast<int>(state.range(0));
  const SurfacePtr s = make(surface, formula);
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::sample_grid(*s, n, n));
  state.counters["points/s"] = benchmark::Counter(double(n) * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_SampleGrid, cone_builtin, "cone", false)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SampleGrid, cone_formula, "cone", true)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SampleGrid, torus_builtin, "torus", false)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SampleGrid, torus_formula, "torus", true)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace
