#include <chrono>
#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/input_source.h"
#include "cli/report_json.h"
#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/methods.h"
#include "core/io/mesh_file.h"

namespace unfurl::cli {

const char* const kFlattenHelp =
    "usage: unfurl flatten <surface-or-mesh-file> --method NAME [--grid NUxNV] [--param k=v ...]\n"
    "                      --out FILE.obj [--report FILE.json]\n"
    "\n"
    "Flattens a built-in surface (sampled on the grid) or a mesh file and writes the 3D positions\n"
    "(v) with the flat coordinates (vt, millimetres for distance-preserving methods); vertices on a\n"
    "seam get one vt per side. The report holds the method, counts, pieces, time and distortion.\n"
    "\n"
    "  --method NAME     flattening method (`unfurl surfaces` lists them); default catmull\n"
    "  --grid NUxNV      grid for built-in surfaces (default: per surface)\n"
    "  --param k=v       built-in surface parameter, repeatable\n"
    "  --out FILE        output mesh (.obj, or .gltf/.glb/.off by extension; OFF drops the vt)\n"
    "  --report FILE     JSON report (fields in README.md)\n";

int cmd_flatten(const Args& args) {
  const ParsedArgs a = parse_args(args, {{"--method", "--grid", "--out", "--report"}, {"--param"}, {}}, "flatten");
  if (a.help) {
    std::cout << kFlattenHelp;
    return 0;
  }
  if (a.positional.size() != 1) throw UsageError("flatten: expected one surface name or mesh file");
  const auto out = a.value("--out");
  if (!out) throw UsageError("flatten: --out FILE is required");
  const std::string method = a.value("--method").value_or("catmull");
  try {
    find_method(method);
  } catch (const InvalidInput& e) {
    throw UsageError(std::string("flatten: ") + e.what());
  }
  std::optional<std::pair<int, int>> grid;
  if (auto g = a.value("--grid")) grid = parse_grid(*g);
  const InputSource in = load_input(a.positional[0], grid, parse_params(a.list("--param")));

  const auto t0 = std::chrono::steady_clock::now();
  const Flattening f = in.grid ? flatten_grid(*in.grid, method) : flatten_mesh(*in.mesh, method);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  const DistortionSummary s = summarize_distortion(f.mesh, {.normalise_area = !f.uv_scale_is_physical});
  write_mesh(*out, f.mesh);
  if (auto rep = a.value("--report")) write_json(*rep, flatten_report(f, in.label, ms, s));
  std::cout << "flattened " << in.label << " with " << method << ": " << f.num_pieces << " piece(s), "
            << f.mesh.num_faces() << " triangles, " << ms << " ms; conformal distortion mean " << s.conformal.mean
            << ", edge-length error mean " << s.edge_length_error.mean << " -> " << *out << "\n";
  return 0;
}

}  // namespace unfurl::cli
