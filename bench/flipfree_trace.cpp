// flipfree's way down on one mesh (issue 13: against libigl's SLIM on the 8k-vertex head scan):
// mean isometric and conformal distortion, E / area and time after n Newton steps, each run from
// scratch, with lscm and arap measured in the same run. Time: process CPU seconds (the machine is
// shared; wall seconds beside them). bench/README.md ("Flip-free discs") gives the command.
//
// With --factor MESH...: the cost of one Newton system's factorisation, Eigen's SimplicialLLT against
// CHOLMOD's supernodal LL^T (sparse_psd_solver.h), for the system at each mesh's scaled Tutte start
// (flip_free.h), alternating the two, CPU milliseconds per factorisation (the least of 5 rounds).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/energy/sparse_psd_solver.h"
#include "core/flatten/energy/symmetric_dirichlet.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/flip_free.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/tutte_embedding.h"
#include "core/io/mesh_file.h"

using namespace unfurl;

namespace {

void row(const std::string& what, const std::function<Flattening()>& method) {
  const std::clock_t c0 = std::clock();
  const auto t0 = std::chrono::steady_clock::now();
  const Flattening f = method();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const DistortionSummary d = summarize_distortion(assembled_mesh(f));
  std::printf("| %s | %d | %d | %.4f | %.4f | %.3f | %.3f |\n", what.c_str(), f.iterations, d.flipped, d.isometric.mean,
              d.conformal.mean, cpu, wall);
  std::fflush(stdout);
}

// CPU ms of one factorisation of `H` by `solver` (analysed already), over `reps` of them.
double factor_ms(SparsePsdSolver& solver, const Eigen::SparseMatrix<double>& H, int reps) {
  const double shift = 1e-10 * mean_diagonal(H);
  const std::clock_t c0 = std::clock();
  for (int i = 0; i < reps; ++i)
    if (!solver.factorize(H, shift)) throw SolverError("the Newton system could not be factored");
  return 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / reps;
}

int factor_table(int argc, char** argv) {
  std::printf(
      "| mesh | unknowns | simplicial ms | supernodal ms | supernodal / simplicial | supernodal chosen |\n"
      "|---|---|---|---|---|---|\n");
  for (int i = 2; i < argc; ++i) {
    const TriMesh m = read_mesh(argv[i]);
    const SymmetricDirichletEnergy energy(m);
    MatrixX2d U = tutte_embedding(m);
    U *= energy.best_scale(U);
    MatrixX2d G;
    Eigen::SparseMatrix<double> H;
    energy.derivatives(U, G, H);
    SparsePsdSolver simplicial(std::numeric_limits<Eigen::Index>::max()), supernodal(0), chosen;
    simplicial.analyze(H);
    supernodal.analyze(H);
    chosen.analyze(H);
    const int reps = std::max(1, static_cast<int>(2e6 / static_cast<double>(H.nonZeros())));
    double a = 1e300, b = 1e300;
    for (int round = 0; round < 5; ++round) {
      a = std::min(a, factor_ms(simplicial, H, reps));
      b = std::min(b, factor_ms(supernodal, H, reps));
    }
    std::printf("| %s | %lld | %.2f | %.2f | %.2f | %s |\n", std::filesystem::path(argv[i]).filename().c_str(),
                static_cast<long long>(H.rows()), a, b, b / a, chosen.supernodal() ? "yes" : "no");
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "--factor") == 0) return factor_table(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MESH [steps...] | --factor MESH...\n", argv[0]);
    return 2;
  }
  const TriMesh m = read_mesh(argv[1]);
  std::vector<int> steps;
  for (int i = 2; i < argc; ++i) steps.push_back(std::atoi(argv[i]));
  if (steps.empty()) steps = {0, 2, 4, 6, 8, 10, 1000};
  std::printf("%s: %d vertices, %d faces\n\n", argv[1], m.num_vertices(), m.num_faces());
  std::printf(
      "| method | iterations | flipped | isometric | conformal | CPU s | wall s |\n|---|---|---|---|---|---|---|\n");
  row("lscm", [&] { return flatten_lscm(m); });
  row("arap", [&] { return flatten_arap(m); });
  for (int k : steps) {
    row("flipfree, at most " + std::to_string(k) + " steps",
        [&] { return flatten_flipfree(m, {.max_iterations = k}); });
  }
  return 0;
}
