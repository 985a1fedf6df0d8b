// Every topological disc among libcgal-demo's meshes (one component, one boundary loop, Euler
// characteristic 1, manifold) flattened by lscm, arap and flipfree: flipped triangles, mean isometric
// and conformal distortion (summarize_distortion), process CPU seconds (the machine is shared: wall
// time swings with the load; "(nc)": not converged), "(overlap)"
// where check_flattening finds the boundary crossing itself. bench/run_disc_corpus.sh writes the table of
// bench/README.md ("Flip-free discs").
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/flip_free.h"
#include "core/flatten/mesh/lscm.h"
#include "core/io/off.h"
#include "core/mesh/validate.h"

using namespace unfurl;

namespace {

bool is_disc(const TriMesh& m) {
  const ValidationReport r = validate(m);
  return r.ok() && r.topology_checked && r.num_components == 1 && r.boundary_loop_lengths.count == 1 &&
         r.euler_characteristic - static_cast<int>(r.isolated_vertices.count) == 1 && r.non_manifold_edges.empty() &&
         r.non_manifold_vertices.empty() && r.orientation_conflicts.empty();
}

struct Row {
  std::string cell;
  int flips = 0;
};

Row run(const std::function<Flattening()>& method) {
  try {
    const std::clock_t c0 = std::clock();
    const Flattening f = method();
    const double s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const DistortionSummary d = summarize_distortion(assembled_mesh(f));
    long long flips = 0, overlaps = 0;
    for (const Problem& p : check_flattening(f)) {
      if (p.kind == Problem::Kind::Flipped) flips += p.count;
      if (p.kind == Problem::Kind::SelfOverlap) overlaps += p.count;
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "%lld%s | %.3f | %.3f | %.2f%s", flips, overlaps ? " (overlap)" : "", d.isometric.mean,
                  d.conformal.mean, s, f.converged ? "" : " (nc)");
    return {buf, static_cast<int>(flips)};
  } catch (const std::exception& e) {
    return {std::string("error: ") + e.what() + " | | |", -1};
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MESH_DIR [max vertices]\n", argv[0]);
    return 2;
  }
  const int max_vertices = argc > 2 ? std::atoi(argv[2]) : 1000000;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(argv[1]))
    if (e.path().extension() == ".off") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::printf("| mesh | V | F | lscm flips | iso | conf | CPU s | arap flips | iso | conf | CPU s | flipfree flips | iso | conf | CPU s | iters |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  int discs = 0, folds[3] = {0, 0, 0};
  for (const auto& path : files) {
    TriMesh m;
    try {
      m = read_off(path.string());
    } catch (const std::exception&) {
      continue;
    }
    if (m.num_vertices() > max_vertices || !is_disc(m)) continue;
    ++discs;
    const Row l = run([&] { return flatten_lscm(m); });
    const Row a = run([&] { return flatten_arap(m); });
    int iters = 0;
    const Row f = run([&] {
      Flattening r = flatten_flipfree(m);
      iters = r.iterations;
      return r;
    });
    folds[0] += l.flips > 0;
    folds[1] += a.flips > 0;
    folds[2] += f.flips != 0;
    std::printf("| %s | %d | %d | %s | %s | %s | %d |\n", path.filename().string().c_str(), m.num_vertices(),
                m.num_faces(), l.cell.c_str(), a.cell.c_str(), f.cell.c_str(), iters);
    std::fflush(stdout);
  }
  std::printf("\n%d discs; folded (or failed, flipfree): lscm %d, arap %d, flipfree %d\n", discs, folds[0], folds[1],
              folds[2]);
  return 0;
}
