// flipfree's way down on one mesh (issue 13: against libigl's SLIM on the 8k-vertex head scan):
// mean isometric and conformal distortion, E / area and time after n Newton steps, each run from
// scratch, with lscm and arap measured in the same run. Time: process CPU seconds (the machine is
// shared; wall seconds beside them). bench/README.md ("Flip-free discs") gives the command.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/flip_free.h"
#include "core/flatten/mesh/lscm.h"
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
  std::printf("| %s | %d | %d | %.4f | %.4f | %.3f | %.3f |\n", what.c_str(), f.iterations, d.flipped,
              d.isometric.mean, d.conformal.mean, cpu, wall);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MESH [steps...]\n", argv[0]);
    return 2;
  }
  const TriMesh m = read_mesh(argv[1]);
  std::vector<int> steps;
  for (int i = 2; i < argc; ++i) steps.push_back(std::atoi(argv[i]));
  if (steps.empty()) steps = {0, 2, 4, 6, 8, 10, 1000};
  std::printf("%s: %d vertices, %d faces\n\n", argv[1], m.num_vertices(), m.num_faces());
  std::printf("| method | iterations | flipped | isometric | conformal | CPU s | wall s |\n|---|---|---|---|---|---|---|\n");
  row("lscm", [&] { return flatten_lscm(m); });
  row("arap", [&] { return flatten_arap(m); });
  for (int k : steps) {
    row("flipfree, at most " + std::to_string(k) + " steps", [&] { return flatten_flipfree(m, {.max_iterations = k}); });
  }
  return 0;
}
