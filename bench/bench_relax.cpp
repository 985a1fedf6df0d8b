// Relaxation (Bennis et al. 1991, section 4): one centroid sweep over a piece covering the
// grid, and the whole develop_relax (development + relaxation under the paper's stopping rule).
#include <benchmark/benchmark.h>

#include <limits>

#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/relax.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace {

using namespace unfurl;

SampledGrid hemisphere(int n) { return sample_grid(*make_builtin_surface("hemisphere", {{"max_latitude", 60}}), n, n); }

GrowOptions whole() {
  const double inf = std::numeric_limits<double>::infinity();
  return {inf, inf};
}

// One Jacobi sweep (candidates, centroid, dispersion) over an n x n piece.
void BM_RelaxSweep(benchmark::State& state, int n) {
  const SampledGrid g = hemisphere(n);
  const GridPiece piece = develop_geodesic(g, {InitialCurve::Family::U, n / 2}, QuadMask::all_free(n, n), whole());
  const CentroidStencil s = centroid_stencil(g, piece.rect);
  MatrixX2d P = piece.P, Q(P.rows(), 2);
  CentroidScratch scratch;
  for (auto _ : state) {
    benchmark::DoNotOptimize(centroid_sweep(s, P, Q, scratch));
    P.swap(Q);
    benchmark::ClobberMemory();
  }
  state.counters["points"] = double(P.rows());
  state.counters["candidates"] = double(s.cand.size());
  state.counters["points/s"] = benchmark::Counter(double(P.rows()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_RelaxSweep, 100x100, 100)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelaxSweep, 300x300, 300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelaxSweep, 1000x1000, 1000)->Unit(benchmark::kMillisecond);

// develop_relax around the central meridian of the whole n x n hemisphere (latitudes to 60 degrees),
// with the default relaxation (energy, Anderson-accelerated, to its stopping rule).
void BM_DevelopRelax(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const SampledGrid g = hemisphere(n);
  int iterations = 0;
  for (auto _ : state) {
    const GridPiece p = develop_relax(g, {InitialCurve::Family::U, n / 2}, QuadMask::all_free(n, n), whole());
    iterations = p.iterations;
    benchmark::DoNotOptimize(p.P.data());
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_DevelopRelax)->Arg(33)->Arg(65)->Arg(129)->Unit(benchmark::kMillisecond);

// Baseline in the same run: the section 3 development of the same piece.
void BM_DevelopGeodesicBaseline(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const SampledGrid g = hemisphere(n);
  for (auto _ : state) {
    const GridPiece p = develop_geodesic(g, {InitialCurve::Family::U, n / 2}, QuadMask::all_free(n, n), whole());
    benchmark::DoNotOptimize(p.P.data());
  }
}
BENCHMARK(BM_DevelopGeodesicBaseline)->Arg(33)->Arg(65)->Arg(129)->Unit(benchmark::kMillisecond);

// Energy relaxation (relax_energy.h, default tolerance 1e-6) of the section 4.1 development.
void BM_RelaxEnergy(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const SampledGrid g = hemisphere(n);
  const GridPiece dev = develop_centroid(g, {InitialCurve::Family::U, n / 2}, QuadMask::all_free(n, n), whole());
  RelaxOptions o;
  o.relaxation = RelaxOptions::Relaxation::Energy;
  int iterations = 0;
  for (auto _ : state) {
    const RelaxResult r = relax_piece(g, dev, o);
    iterations = r.piece.iterations;
    benchmark::DoNotOptimize(r.piece.P.data());
  }
  state.counters["iterations"] = iterations;
}
BENCHMARK(BM_RelaxEnergy)->Arg(33)->Arg(65)->Arg(129)->Unit(benchmark::kMillisecond);

}  // namespace

// The whole relax method (automatic pieces, development, relaxation) on long thin grids of the
// cone, L x 2 and 2 x L: the cost per point must not grow with L (it grew as L^2 while the section
// 4.1 metric summed the transversals from the initial curve again for every new curve).
void BM_RelaxLongGrid(benchmark::State& state, bool along_u) {
  const int L = static_cast<int>(state.range(0));
  const SampledGrid g = sample_grid(*make_builtin_surface("cone"), along_u ? L : 2, along_u ? 2 : L);
  for (auto _ : state) {
    const Flattening f = flatten_grid(g, "relax");
    benchmark::DoNotOptimize(assembled_mesh(f).UV.data());
  }
  // Seconds per grid point (printed with an SI prefix, e.g. 20u): flat when the cost is linear.
  state.counters["time_per_point"] = benchmark::Counter(static_cast<double>(state.iterations()) * 2.0 * L,
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_RelaxLongGrid, Lx2, true)->Arg(2000)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelaxLongGrid, 2xL, false)->Arg(2000)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond);
