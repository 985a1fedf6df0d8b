// ARAP's starts side by side (issue 13, part 6; bench/README.md, "ARAP's one-factor start"): arap_solve
// from the LSCM map (ArapStart::Lscm, the start before the one-factor start was built), from the
// one-factor start alone (OneFactor) and by the default rule (Automatic), on each mesh given, one
// after the other in the same process: process CPU seconds, iterations, final E / area, flipped
// triangles and area-weighted mean isometric distortion; the last column is Automatic's start.
// usage: unfurl_arap_starts MESH_FILE|N ...   (N: the opened hemisphere of N x N samples)
#include <cctype>
#include <cstdio>
#include <ctime>
#include <string>

#include "core/analysis/distortion.h"
#include "core/flatten/flattening.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/io/mesh_file.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"

using namespace unfurl;

namespace {

double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

const char* name(ArapStart s) {
  switch (s) {
    case ArapStart::Automatic:
      return "automatic";
    case ArapStart::Lscm:
      return "lscm";
    case ArapStart::OneFactor:
      return "one factor";
  }
  return "?";
}

}  // namespace

int main(int argc, char** argv) {
  std::printf("| mesh | F | start | CPU s | iterations | E / area | flips | isometric | chosen |\n");
  std::printf("|---|---:|---|---:|---:|---:|---:|---:|---|\n");
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    TriMesh m;
    try {
      m = std::isdigit(static_cast<unsigned char>(arg[0]))
              ? open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), std::stoi(arg), std::stoi(arg)))
              : read_mesh(arg);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", arg.c_str(), e.what());
      continue;
    }
    const std::string label = arg.substr(arg.find_last_of('/') + 1);
    for (ArapStart s : {ArapStart::Lscm, ArapStart::OneFactor, ArapStart::Automatic}) {
      try {
        ArapOptions o;
        o.start = s;
        const double t0 = cpu();
        const ArapResult r = arap_solve(m, o);
        const double t = cpu() - t0;
        const Flattening f = flatten_arap(m, o);  // the same map as a Flattening, for its distortion
        const DistortionSummary d = summarize_distortion(assembled_mesh(f));
        std::printf("| %s | %d | %s | %.3f | %d | %.6f | %d | %.4f | %s%s |\n", label.c_str(), m.num_faces(), name(s),
                    t, r.iterations, r.energy.back(), d.flipped, d.isometric.mean, name(r.start),
                    r.fell_back ? " (both run)" : "");
      } catch (const std::exception& e) {
        std::printf("| %s | %d | %s | - | - | - | - | - | %s |\n", label.c_str(), m.num_faces(), name(s), e.what());
      }
    }
  }
}
