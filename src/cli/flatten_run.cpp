#include "cli/flatten_run.h"

#include <chrono>

#include "core/error.h"
#include "core/flatten/grid/catmull.h"
#include "core/flatten/grid/last_regions.h"

namespace unfurl::cli {

const char* const kFlattenOptionsHelp =
    "  --method NAME     flattening method (`unfurl surfaces` lists them)\n"
    "  --grid NUxNV      grid for built-in surfaces (default: per surface)\n"
    "  --param k=v       built-in surface parameter, repeatable\n"
    "  --curve SPEC      initial curve of a piece, repeatable, in order: u=I (the curve C_I.),\n"
    "                    v=J (C_.J), optionally with an index range, e.g. v=5:10-40; or auto\n"
    "                    (the default when no curve is given: cover the rest automatically)\n"
    "  --auto-rule R     largest-piece (the candidate growing the largest piece, default) or\n"
    "                    least-kg (the curve of least mean geodesic curvature)\n"
    "  --threshold T     distortion threshold of piece growth on both sides (default 0.05)\n"
    "  --threshold-left T, --threshold-right T   separate thresholds\n"
    "  --relaxation R    relax only: centroid (Bennis 4.2, default) or energy (local/global,\n"
    "                    minimises the stated energy of relax_energy.h)\n"
    "  --update U        relax centroid update: jacobi (the paper's, default), damped, gauss-seidel\n"
    "  --cut last-regions  shoe-last only: sole, interior and exterior side as three pieces\n";

std::vector<std::string> flatten_valued_flags() {
  return {"--method",    "--grid", "--threshold",  "--threshold-left", "--threshold-right",
          "--auto-rule", "--cut",  "--relaxation", "--update"};
}
std::vector<std::string> flatten_repeated_flags() { return {"--param", "--curve"}; }

namespace {
FlattenOptions flatten_options(const ParsedArgs& a) {
  FlattenOptions o;
  PiecesOptions& p = o.pieces;
  const double both = a.value("--threshold") ? parse_number(*a.value("--threshold"), "--threshold") : 0.05;
  p.grow.threshold_left =
      a.value("--threshold-left") ? parse_number(*a.value("--threshold-left"), "--threshold-left") : both;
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
  if (auto r = a.value("--relaxation")) {
    if (*r == "centroid") {
      o.relax.relaxation = RelaxOptions::Relaxation::Centroid;
    } else if (*r == "energy") {
      o.relax.relaxation = RelaxOptions::Relaxation::Energy;
    } else {
      throw UsageError("--relaxation: '" + *r + "' is not centroid or energy");
    }
  }
  if (auto u = a.value("--update")) {
    if (*u == "jacobi") {
      o.relax.update = RelaxOptions::Update::Jacobi;
    } else if (*u == "damped") {
      o.relax.update = RelaxOptions::Update::Damped;
    } else if (*u == "gauss-seidel") {
      o.relax.update = RelaxOptions::Update::GaussSeidel;
    } else {
      throw UsageError("--update: '" + *u + "' is not jacobi, damped or gauss-seidel");
    }
  }
  if (auto c = a.value("--cut"); c && *c != "last-regions") throw UsageError("--cut: '" + *c + "' is not last-regions");
  return o;
}
}  // namespace

FlattenRun run_flatten(const ParsedArgs& a, const std::string& command, const std::string& default_method) {
  if (a.positional.size() != 1) throw UsageError(command + ": expected one surface name or mesh file");
  const std::string method = a.value("--method").value_or(default_method);
  try {
    find_method(method);
  } catch (const InvalidInput& e) {
    throw UsageError(command + ": " + e.what());
  }
  std::optional<std::pair<int, int>> grid;
  if (auto g = a.value("--grid")) grid = parse_grid(*g);
  const FlattenOptions opts = flatten_options(a);
  FlattenRun run;
  run.in = load_input(a.positional[0], grid, parse_params(a.list("--param")));
  const bool cut_last = a.value("--cut").has_value();
  if (cut_last && (!run.in.grid || run.in.grid->surface_name != "shoe-last"))
    throw UsageError(command + ": --cut last-regions applies to the shoe-last only");
  const auto t0 = std::chrono::steady_clock::now();
  if (run.in.grid) {
    run.result = cut_last ? flatten_last_regions(*run.in.grid, method, opts) : flatten_grid(*run.in.grid, method, opts);
  } else {
    try {
      run.result = flatten_mesh(*run.in.mesh, method);
    } catch (const InvalidInput& e) {  // the method refuses this mesh: say which file
      throw InvalidInput(error_message(run.in.label, e.what()));
    }
  }
  run.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (run.in.grid) run.catmull = flatten_catmull(*run.in.grid).mesh;
  return run;
}

}  // namespace unfurl::cli
