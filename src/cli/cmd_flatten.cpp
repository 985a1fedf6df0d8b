#include <chrono>
#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/input_source.h"
#include "cli/report_json.h"
#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/last_regions.h"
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
    "  --curve SPEC      initial curve of a piece, repeatable, in order: u=I (the curve C_I.),\n"
    "                    v=J (C_.J), optionally with an index range, e.g. v=5:10-40; or auto\n"
    "                    (the default when no curve is given: cover the rest automatically)\n"
    "  --auto-rule R     largest-piece (the candidate growing the largest piece, default) or\n"
    "                    least-kg (the curve of least mean geodesic curvature)\n"
    "  --threshold T     distortion threshold of piece growth on both sides (default 0.05)\n"
    "  --threshold-left T, --threshold-right T   separate thresholds\n"
    "  --cut last-regions  shoe-last only: sole, interior and exterior side as three pieces\n"
    "  --grid NUxNV      grid for built-in surfaces (default: per surface)\n"
    "  --param k=v       built-in surface parameter, repeatable\n"
    "  --out FILE        output mesh (.obj, or .gltf/.glb/.off by extension; OFF drops the vt)\n"
    "  --report FILE     JSON report (fields in README.md)\n";

namespace {
FlattenOptions flatten_options(const ParsedArgs& a) {
  FlattenOptions o;
  PiecesOptions& p = o.pieces;
  const double both = a.value("--threshold") ? parse_number(*a.value("--threshold"), "--threshold") : 0.05;
  p.grow.threshold_left = a.value("--threshold-left") ? parse_number(*a.value("--threshold-left"), "--threshold-left") : both;
  p.grow.threshold_right =
      a.value("--threshold-right") ? parse_number(*a.value("--threshold-right"), "--threshold-right") : both;
  if (p.grow.threshold_left < 0 || p.grow.threshold_right < 0) throw UsageError("--threshold: must not be negative");
  const std::vector<std::string> curves = a.list("--curve");
  p.auto_cover = curves.empty();
  for (const std::string& c : curves) {
    InitialCurve curve;
    if (parse_curve(c, curve)) {
      p.curves.push_back(curve);
    } else {
      p.auto_cover = true;
    }
  }
  if (auto r = a.value("--auto-rule")) {
    if (*r == "least-kg") {
      p.rule = AutoRule::LeastGeodesicCurvature;
    } else if (*r == "largest-piece") {
      p.rule = AutoRule::LargestPiece;
    } else {
      throw UsageError("--auto-rule: '" + *r + "' is not least-kg or largest-piece");
    }
  }
  if (auto c = a.value("--cut"); c && *c != "last-regions") throw UsageError("--cut: '" + *c + "' is not last-regions");
  return o;
}
}  // namespace

int cmd_flatten(const Args& args) {
  const ParsedArgs a = parse_args(args,
                                  {{"--method", "--grid", "--out", "--report", "--threshold", "--threshold-left",
                                    "--threshold-right", "--auto-rule", "--cut"},
                                   {"--param", "--curve"},
                                   {}},
                                  "flatten");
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
  const FlattenOptions opts = flatten_options(a);
  const InputSource in = load_input(a.positional[0], grid, parse_params(a.list("--param")));
  const bool cut_last = a.value("--cut").has_value();
  if (cut_last && (!in.grid || in.grid->surface_name != "shoe-last"))
    throw UsageError("flatten: --cut last-regions applies to the shoe-last only");

  const auto t0 = std::chrono::steady_clock::now();
  const Flattening f = in.grid ? (cut_last ? flatten_last_regions(*in.grid, method, opts) : flatten_grid(*in.grid, method, opts))
                               : flatten_mesh(*in.mesh, method);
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
