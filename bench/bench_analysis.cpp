// Distortion analysis of a flattening: per-triangle affine maps and the summary indices.
#include <benchmark/benchmark.h>

#include "core/analysis/distortion.h"
#include "core/flatten/grid/catmull.h"
#include "core/surface/builtin_surfaces.h"

namespace {

unfurl::TriMesh catmull_mesh(int n) {
  const unfurl::SampledGrid g = unfurl::sample_grid(*unfurl::make_builtin_surface("shoe-last"), n, n);
  return unfurl::assembled_mesh(flatten_catmull(g));
}

void BM_AffineDistortion(benchmark::State& state) {
  const unfurl::TriMesh m = catmull_mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::affine_distortion(m));
  state.counters["triangles"] = double(m.num_faces());
  state.counters["tris/s"] = benchmark::Counter(double(m.num_faces()), benchmark::Counter::kIsIterationInvariantRate);
}
// 708 x 708 grid: 1.0M triangles.
BENCHMARK(BM_AffineDistortion)->Arg(100)->Arg(708)->Unit(benchmark::kMillisecond);

void BM_SummarizeDistortion(benchmark::State& state) {
  const unfurl::TriMesh m = catmull_mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::summarize_distortion(m));
  state.counters["triangles"] = double(m.num_faces());
  state.counters["tris/s"] = benchmark::Counter(double(m.num_faces()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SummarizeDistortion)->Arg(100)->Arg(708)->Unit(benchmark::kMillisecond);

}  // namespace

#include "core/mesh/topology.h"
#include "core/mesh/validate.h"

namespace {

// Edges, boundary loops and components of the grid's mesh (1.0M triangles at 708 x 708).
void BM_EdgeTopology(benchmark::State& state) {
  const unfurl::TriMesh m = catmull_mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const unfurl::EdgeTopology t = unfurl::edge_topology(m);
    benchmark::DoNotOptimize(unfurl::boundary_loops(m, t));
    benchmark::DoNotOptimize(unfurl::connected_components(m, t));
  }
  state.counters["triangles"] = double(m.num_faces());
}
BENCHMARK(BM_EdgeTopology)->Arg(100)->Arg(708)->Unit(benchmark::kMillisecond);

void BM_Validate(benchmark::State& state) {
  const unfurl::TriMesh m = catmull_mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::validate(m));
  state.counters["triangles"] = double(m.num_faces());
}
BENCHMARK(BM_Validate)->Arg(100)->Arg(708)->Unit(benchmark::kMillisecond);

}  // namespace
