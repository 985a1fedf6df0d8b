#pragma once
// The evaluation loop the surface benchmarks share (bench_formula.cpp, bench_cad.cpp): a surface's
// position and first and second derivatives at n x n points spread evenly over its domain, per
// benchmark iteration, counted as points per second.
#include <benchmark/benchmark.h>

#include "core/surface/parametric_surface.h"

namespace unfurl::bench {

inline void derivative_sweep(benchmark::State& state, const ParametricSurface& s, int n) {
  const ParamDomain d = s.domain();
  for (auto _ : state)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double u = d.u0 + (d.u1 - d.u0) * i / (n - 1), v = d.v0 + (d.v1 - d.v0) * j / (n - 1);
        benchmark::DoNotOptimize(s.derivatives(u, v));
      }
  state.counters["points/s"] = benchmark::Counter(double(n) * n, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace unfurl::bench
