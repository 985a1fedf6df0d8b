// lae's way down on one mesh (issue 13): E / area of every iterate, held triangles, the shares of
// their area the triangles keep, steps cut and CPU time of lae_solve (lae.h), one piece per component. bench/README.md
// ("Every mesh method at 10k, 100k and 1M faces") gives the command. usage: unfurl_lae_trace MESH [--alpha A] [--start
// automatic|tutte|lscm] [--max-iterations N]
//                              [--tolerance T] [--trace]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <string>

#include "core/error.h"
#include "core/flatten/energy/length_area_energy.h"
#include "core/flatten/mesh/lae.h"
#include "core/io/mesh_file.h"

using namespace unfurl;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: unfurl_lae_trace MESH [--alpha A] [--start automatic|tutte|lscm] "
                 "[--max-iterations N] [--tolerance T] [--trace]\n");
    return 2;
  }
  LaeOptions o;
  bool trace = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : "";
    if (a == "--alpha")
      o.alpha = std::atof(v), ++i;
    else if (a == "--max-iterations")
      o.max_iterations = std::atoi(v), ++i;
    else if (a == "--tolerance")
      o.tolerance = std::atof(v), ++i;
    else if (a == "--trace")
      trace = true;
    else if (a == "--start") {
      const std::string s = v;
      ++i;
      if (s == "automatic")
        o.start = LaeOptions::Start::Automatic;
      else if (s == "tutte")
        o.start = LaeOptions::Start::Tutte;
      else if (s == "lscm")
        o.start = LaeOptions::Start::Lscm;
      else {
        std::fprintf(stderr, "unfurl_lae_trace: unknown start %s\n", s.c_str());
        return 2;
      }
    } else {
      std::fprintf(stderr, "unfurl_lae_trace: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  try {
    const TriMesh m = read_mesh(argv[1]);
    const std::clock_t c0 = std::clock();
    const LaeResult r = lae_solve(m, o);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    for (size_t k = 0; k < r.energy.size(); ++k) {
      std::printf("piece %zu from %s: E / area %.6g -> %.6g, %d iterations%s, %d held\n", k, r.start[k].c_str(),
                  r.energy[k].front(), r.energy[k].back(), r.piece_iterations[k],
                  r.piece_converged[k] ? "" : " (not converged)", r.piece_held[k]);
      if (trace)
        for (size_t n = 0; n < r.energy[k].size(); ++n) std::printf("  %zu %.9g\n", n, r.energy[k][n]);
    }
    {  // the share of its area each triangle keeps, binned
      const LengthAreaEnergy E(m, o.alpha);
      const Eigen::VectorXd D = signed_double_areas(E.faces(), r.uv);
      int h[8] = {0};
      for (Eigen::Index t = 0; t < D.size(); ++t) {
        const double x = D[t] / E.face_area2()[t];
        int b = x < 1e-4 ? 0 : x < 1e-3 ? 1 : x < 1e-2 ? 2 : x < 3e-2 ? 3 : x < 0.1 ? 4 : x < 0.3 ? 5 : x < 1 ? 6 : 7;
        ++h[b];
      }
      std::printf(
          "triangles keeping a share x of their area: x <1e-4 %d, <1e-3 %d, <1e-2 %d, <3e-2 %d, <0.1 %d, <0.3 %d, <1 "
          "%d, >=1 %d\n",
          h[0], h[1], h[2], h[3], h[4], h[5], h[6], h[7]);
    }
    std::printf("capped steps %d, factorisations %d, CPU %.3f s\n", r.capped_steps, r.factorizations, cpu);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
