#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/report_json.h"
#include "core/analysis/distortion.h"
#include "core/flatten/methods.h"
#include "core/io/mesh_file.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::cli {

const char* const kDemoHelp =
    "usage: unfurl demo [--out DIR]\n"
    "\n"
    "Flattens the cone, the hemisphere and the shoe last with every method and prints what was\n"
    "flattened and its distortion. With --out, also writes each result (OBJ with vt) and its JSON\n"
    "report into DIR.\n";

int cmd_demo(const Args& args) {
  const ParsedArgs a = parse_args(args, {{"--out"}, {}, {}}, "demo");
  if (a.help) {
    std::cout << kDemoHelp;
    return 0;
  }
  if (!a.positional.empty()) throw UsageError("demo: takes no positional arguments");
  const auto out_dir = a.value("--out");
  if (out_dir) std::filesystem::create_directories(*out_dir);

  std::printf("Unfurl demo: the first seed's surfaces, flattened by every method the core has.\n");
  std::printf("Distortion per triangle from the affine map f (Azariadis eqs. 25-37): conformal = d_p/d_q,\n");
  std::printf("area = max(d_p d_q, 1/(d_p d_q)); h = homogeneity (eq. 36), r = aspect ratio (eq. 37).\n\n");
  std::printf("%-11s %-8s %-9s %6s %6s %9s %9s %9s %9s %7s %7s %9s\n", "surface", "grid", "method", "pieces",
              "tris", "conf.mean", "conf.max", "area.max", "edge.err", "h", "r", "time ms");
  for (const char* name : {"cone", "hemisphere", "shoe-last"}) {
    const auto [nu, nv] = builtin_default_grid(name);
    const SampledGrid g = sample_grid(*make_builtin_surface(name), nu, nv);
    for (const MethodInfo& m : flatten_methods()) {
      if (!m.grids) continue;
      const auto t0 = std::chrono::steady_clock::now();
      const Flattening f = flatten_grid(g, m.name);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const DistortionSummary s = summarize_distortion(f.mesh, {.normalise_area = !f.uv_scale_is_physical});
      const std::string grid = std::to_string(nu) + "x" + std::to_string(nv);
      std::printf("%-11s %-8s %-9s %6d %6d %9.4f %9.4f %9.4f %9.4f %7.4f %7.4f %9.2f\n", name, grid.c_str(),
                  m.name.c_str(), f.num_pieces, f.mesh.num_faces(), s.conformal.mean, s.conformal.max, s.area.max,
                  s.edge_length_error.mean, s.homogeneity, s.aspect_ratio, ms);
      if (out_dir) {
        const std::string stem = *out_dir + "/" + name + "_" + m.name;
        write_mesh(stem + ".obj", f.mesh);
        write_json(stem + ".json", flatten_report(f, name, ms, s));
      }
    }
  }
  if (out_dir) std::printf("\nwrote meshes (OBJ with vt) and reports (JSON) to %s\n", out_dir->c_str());
  return 0;
}

}  // namespace unfurl::cli
