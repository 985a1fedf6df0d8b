// The mesh methods' solvers (issue 13): LSCM as the Hermitian form of lscm_solver.h against the
// normal equations it replaced (lscm_normal_equations.h, the baseline, same run), the re-solve from a
// kept factor, and ARAP (whose start is that LSCM), on open hemisphere grids of about 10k, 100k and
// (with UNFURL_BENCH_1M=1) 1M triangles. bench/run_solver_bench.sh makes the table of bench/README.md.
//
//   unfurl_solver_bench [google benchmark flags]    the benchmarks
//   unfurl_solver_bench --peak METHOD N             one run of METHOD (mesh, old, lscm, arap) on the
//                                                   N x N grid, for /usr/bin/time -v's peak memory
//   unfurl_solver_bench --bytes-per-face [N ...]    each of mesh, lscm and arap run alone (--peak in a
//                                                   child process) on each N x N grid (default 72 225
//                                                   708: 10k, 100k, 1M faces): peak resident bytes of
//                                                   the method less the mesh alone's, per face
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/lscm_solver.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/surface/builtin_surfaces.h"
#include "lscm_normal_equations.h"

namespace {

using unfurl::TriMesh;

// The opened hemisphere grid (Bennis' hemisphere, radius 50 mm), n x n samples: 2 (n-1)^2 triangles
// less the pole's degenerate ones. n = 72, 225, 708: 9940, 99904, 998284 triangles.
const TriMesh& hemisphere(int n) {
  static std::map<int, TriMesh> cache;
  auto it = cache.find(n);
  if (it == cache.end())
    it = cache.emplace(n, unfurl::open_grid_mesh(unfurl::sample_grid(*unfurl::make_builtin_surface("hemisphere"), n, n)))
             .first;
  return it->second;
}

void set_counters(benchmark::State& state, const TriMesh& m) {
  state.counters["faces"] = m.num_faces();
  state.counters["faces/s"] = benchmark::Counter(m.num_faces(), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_LscmNormalEquations(benchmark::State& state) {
  const TriMesh& m = hemisphere(static_cast<int>(state.range(0)));
  unfurl::LscmResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = unfurl::lscm_solve_normal_equations(m));
  // How far the two formulations' maps are apart, relative to the map's size (round-off).
  const unfurl::LscmResult n = unfurl::lscm_solve(m);
  state.counters["max_diff_rel"] = (r.uv - n.uv).cwiseAbs().maxCoeff() / n.uv.cwiseAbs().maxCoeff();
  set_counters(state, m);
}

void BM_LscmSolve(benchmark::State& state) {
  const TriMesh& m = hemisphere(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::lscm_solve(m));
  const unfurl::LscmSolver s(m);
  state.counters["unknowns"] = s.num_unknowns();
  set_counters(state, m);
}

// The whole method as the CLI and the viewer run it: solve, layout, the Flattening's own checks.
void BM_Lscm(benchmark::State& state) {
  const TriMesh& m = hemisphere(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::flatten_lscm(m));
  set_counters(state, m);
}

// A re-solve with the pins moved: the factor kept, back-substitution only.
void BM_LscmResolve(benchmark::State& state) {
  const TriMesh& m = hemisphere(static_cast<int>(state.range(0)));
  const unfurl::LscmSolver s(m);
  unfurl::MatrixX2d pins = s.default_pin_uv();
  int k = 0;
  for (auto _ : state) {
    pins(1, 1) = ++k % 2 ? 10.0 : -10.0;
    benchmark::DoNotOptimize(s.solve(pins));
  }
  set_counters(state, m);
}

void BM_Arap(benchmark::State& state) {
  const TriMesh& m = hemisphere(static_cast<int>(state.range(0)));
  int iterations = 0;
  for (auto _ : state) {
    const unfurl::Flattening f = unfurl::flatten_arap(m);
    iterations = f.iterations;
  }
  state.counters["arap_iterations"] = iterations;
  set_counters(state, m);
}

int peak(const char* method, int n) {
  const TriMesh& m = hemisphere(n);
  const std::string w = method;
  double check = 0;
  if (w == "old") {
    check = unfurl::lscm_solve_normal_equations(m).uv.norm();
  } else if (w == "lscm") {
    check = unfurl::assembled_mesh(unfurl::flatten_lscm(m)).UV.norm();
  } else if (w == "arap") {
    check = unfurl::assembled_mesh(unfurl::flatten_arap(m)).UV.norm();
  } else if (w != "mesh") {
    std::fprintf(stderr, "unknown method %s (mesh, old, lscm, arap)\n", method);
    return 2;
  }
  std::printf("%s %d: %d faces, |uv| %.6g\n", method, n, m.num_faces(), check);
  return 0;
}

// Peak resident set size (bytes) of `self --peak method n` run as a child process; -1 on failure.
double child_peak_bytes(const char* self, const char* method, int n) {
  const std::string size = std::to_string(n);
  std::fflush(stdout);  // else the child's freopen writes the parent's buffered lines once more
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (!freopen("/dev/null", "w", stdout)) _exit(127);
    execl(self, self, "--peak", method, size.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  if (wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return static_cast<double>(ru.ru_maxrss) * 1024.0;  // Linux: kilobytes
}

// The memory table: per grid, the peak of the mesh alone and each method's peak less it, per face.
int bytes_per_face(const char* self, int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 2; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {72, 225, 708};
  std::printf("| faces | mesh alone, MB | lscm, bytes per face | arap, bytes per face |\n|---:|---:|---:|---:|\n");
  for (int n : sizes) {
    const int faces = unfurl::open_grid_mesh(unfurl::sample_grid(*unfurl::make_builtin_surface("hemisphere"), n, n))
                          .num_faces();
    const double mesh = child_peak_bytes(self, "mesh", n);
    const double lscm = child_peak_bytes(self, "lscm", n), arap = child_peak_bytes(self, "arap", n);
    if (mesh < 0 || lscm < 0 || arap < 0) {
      std::fprintf(stderr, "a --peak run on the %dx%d grid failed\n", n, n);
      return 1;
    }
    std::printf("| %d | %.1f | %.0f | %.0f |\n", faces, mesh / 1048576.0, (lscm - mesh) / faces, (arap - mesh) / faces);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--peak") == 0) return peak(argv[2], std::atoi(argv[3]));
  if (argc >= 2 && std::strcmp(argv[1], "--bytes-per-face") == 0) return bytes_per_face("/proc/self/exe", argc, argv);
  // As bench_main.cpp: keep freed memory in the heap (no fresh mmap and page faults per iteration).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const bool large = std::getenv("UNFURL_BENCH_1M") && std::strcmp(std::getenv("UNFURL_BENCH_1M"), "1") == 0;
  for (int n : {72, 225, 708}) {
    if (n == 708 && !large) continue;
    benchmark::RegisterBenchmark("BM_LscmNormalEquations", BM_LscmNormalEquations)->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_LscmSolve", BM_LscmSolve)->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_Lscm", BM_Lscm)->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_LscmResolve", BM_LscmResolve)->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_Arap", BM_Arap)->Arg(n)->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
