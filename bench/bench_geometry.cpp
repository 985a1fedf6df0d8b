// Discrete differential geometry on torus meshes (issue 4): angle-defect K and cotangent H,
// Algorithm 1's shape operator, and the cotangent Laplace-Beltrami matrix.
#include <benchmark/benchmark.h>

#include "core/geometry/laplace_beltrami.h"
#include "core/geometry/mesh_curvature.h"
#include "core/geometry/shape_operator.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"

namespace {

// Closed torus, (2m + 1) x (m + 1) samples welded: 4 m^2 triangles (m = 158: 99.9k, m = 500: 1.0M).
unfurl::TriMesh torus_mesh(int m) {
  return unfurl::grid_to_mesh(unfurl::sample_grid(*unfurl::make_builtin_surface("torus"), 2 * m + 1, m + 1));
}

void set_counters(benchmark::State& state, const unfurl::TriMesh& m) {
  state.counters["triangles"] = double(m.num_faces());
  state.counters["tris/s"] = benchmark::Counter(double(m.num_faces()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_GeometryMeshCurvature(benchmark::State& state) {
  const unfurl::TriMesh m = torus_mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::mesh_curvature(m));
  set_counters(state, m);
}
BENCHMARK(BM_GeometryMeshCurvature)->Arg(158)->Arg(500)->Unit(benchmark::kMillisecond);

void BM_GeometryShapeOperator(benchmark::State& state) {
  const unfurl::TriMesh m = torus_mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::shape_operator(m));
  set_counters(state, m);
}
BENCHMARK(BM_GeometryShapeOperator)->Arg(158)->Arg(500)->Unit(benchmark::kMillisecond);

void BM_GeometryCotangentLaplacian(benchmark::State& state) {
  const unfurl::TriMesh m = torus_mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::laplace_beltrami(m, unfurl::LaplaceWeights::cotangent));
  set_counters(state, m);
}
BENCHMARK(BM_GeometryCotangentLaplacian)->Arg(158)->Arg(500)->Unit(benchmark::kMillisecond);

}  // namespace
