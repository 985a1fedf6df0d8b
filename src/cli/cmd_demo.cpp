#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/parse/output_file.h"
#include "cli/render_views.h"
#include "cli/report_json.h"
#include "core/analysis/distortion.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/grid/catmull.h"
#include "core/flatten/grid/last_regions.h"
#include "core/flatten/registry.h"
#include "core/io/mesh_file.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::cli {

const char* const kDemoHelp =
    "usage: unfurl demo [--out DIR] [--no-images]\n"
    "\n"
    "Flattens the cone, the hemisphere and the shoe last with every grid method and prints what was\n"
    "flattened and its distortion, then renders a gallery offscreen (Catmull vs flattened, heat map,\n"
    "pattern) as PNGs into DIR (default ./gallery), with each result (OBJ with vt) and its report.\n";

int cmd_demo(const Args& args) {
  const ParsedArgs a = parse_args(args, {{"--out"}, {}, {"--no-images"}}, "demo");
  if (a.help) {
    std::cout << kDemoHelp;
    return 0;
  }
  if (!a.positional.empty()) throw UsageError("demo: takes no positional arguments");
  const std::optional<std::string> out_dir = a.value("--out").value_or("gallery");
  std::filesystem::create_directories(*out_dir);
  const bool images = !a.has("--no-images");
  OutputSet outputs;  // committed at the end: a failed demo replaces none of an earlier gallery
  auto write = [&](const std::string& path, OutputKind kind, const std::string& bytes) {
    outputs.declare("--out", path, kind);
    outputs.write(path, bytes);
  };

  std::printf("Unfurl demo: the first seed's surfaces, flattened by every method the core has.\n");
  std::printf("Distortion per triangle from the affine map f (Azariadis eqs. 25-37): conformal = d_p/d_q,\n");
  std::printf("area = max(d_p d_q, 1/(d_p d_q)); h = homogeneity (eq. 36), r = aspect ratio (eq. 37).\n\n");
  std::printf("%-11s %-8s %-9s %6s %6s %9s %9s %9s %9s %7s %7s %9s %8s\n", "surface", "grid", "method", "pieces", "tris",
              "conf.mean", "conf.max", "area.max", "edge.err", "h", "r", "time ms", "problems");
  int total_problems = 0;
  for (const char* name : {"cone", "hemisphere", "shoe-last"}) {
    const auto [nu, nv] = builtin_default_grid(name);
    const SampledGrid g = sample_grid(*make_builtin_surface(name), nu, nv);
    for (const MethodInfo& m : flatten_methods()) {
      if (!m.grids) continue;
      const auto t0 = std::chrono::steady_clock::now();
      Flattening f = flatten_grid(g, m.name);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const TriMesh mesh = assembled_mesh(f);
      const DistortionSummary s = summarize_distortion(mesh, {.normalise_area = !f.uv_scale_is_physical});
      const std::string grid = std::to_string(nu) + "x" + std::to_string(nv);
      const std::vector<Problem> problems = check_flattening(f);
      std::printf("%-11s %-8s %-9s %6d %6d %9.4f %9.4f %9.4f %9.4f %7.4f %7.4f %9.2f %8zu\n", name, grid.c_str(),
                  m.name.c_str(), f.num_pieces, mesh.num_faces(), s.conformal.mean, s.conformal.max, s.area.max,
                  s.edge_length_error.mean, s.homogeneity, s.aspect_ratio, ms, problems.size());
      for (const Problem& p : problems) std::printf("    problem: %s\n", p.text().c_str());
      total_problems += static_cast<int>(problems.size());
      {
        const std::string stem = *out_dir + "/" + name + "_" + m.name;
        write(stem + ".obj", OutputKind::mesh, encode_mesh(mesh, stem + ".obj"));
        measure_charts(f);
        write(stem + ".json", OutputKind::json, flatten_report(f, name, LengthUnit::mm, ms, s, problems).dump(2) + "\n");
      }
    }
  }
  if (images) {
    std::printf("\nGallery (offscreen OpenGL through OSMesa, 10 mm checker):\n");
    struct Shot {
      const char* surface;
      const char* method;
      bool last_regions;
      const char* view;
      const char* file;
    };
    const Shot shots[] = {
        {"cone", "geodesic", false, "split", "cone_split.png"},
        {"cone", "geodesic", false, "pattern", "cone_pattern.png"},
        {"hemisphere", "relax", false, "split", "hemisphere_split.png"},
        {"hemisphere", "relax", false, "heat", "hemisphere_heat_conformal.png"},
        {"shoe-last", "relax", true, "split", "shoe_last_split.png"},
        {"shoe-last", "relax", true, "pattern", "shoe_last_pattern.png"},
        {"shoe-last", "relax", true, "heat", "shoe_last_heat_area.png"},
    };
    for (const Shot& s : shots) {
      const auto [nu, nv] = builtin_default_grid(s.surface);
      const SurfacePtr surf = make_builtin_surface(s.surface);
      const SampledGrid g = sample_grid(*surf, nu, nv);
      const Flattening f = s.last_regions ? flatten_last_regions(g, s.method) : flatten_grid(g, s.method);
      RenderRequest req;
      req.view = s.view;
      req.field = std::string(s.file).find("area") != std::string::npos ? "area" : "conformal";
      if (std::string(s.surface) == "shoe-last") {  // from the lateral side, a little above the sole
        req.yaw = -120;
        req.pitch = 18;
      }
      const std::string path = *out_dir + "/" + s.file;
      write(path, OutputKind::png, render_png(f, assembled_mesh(flatten_catmull(g)), &g, surf.get(), req, path));
      std::printf("  %-44s %s, %s, view %s\n", path.c_str(), s.surface, s.method, s.view);
    }
  }
  outputs.commit();
  std::printf("\nwrote meshes (OBJ with vt), reports (JSON)%s to %s\n", images ? " and images (PNG)" : "",
              out_dir->c_str());
  std::printf("%d problem(s) found in the results above%s\n", total_problems,
              total_problems ? " (listed under their rows; the report of each lists them too)" : "");
  return 0;
}

}  // namespace unfurl::cli
