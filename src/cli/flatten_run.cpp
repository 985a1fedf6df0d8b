#include "cli/flatten_run.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "cli/parse/memory_check.h"
#include "cli/parse/did_you_mean.h"
#include "cli/parse/face_groups.h"
#include "cli/progress_bar.h"
#include "core/error.h"
#ifdef UNFURL_HAVE_CAD
#include "core/cad/join_faces.h"
#endif
#include "core/flatten/grid/catmull.h"
#include "core/flatten/grid/last_regions.h"
#include "core/flatten/flatten_cut.h"
#include "core/flatten/memory_estimate.h"
#include "core/io/surface_curves_json.h"
#include "core/flatten/mesh/mesh_curve.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::cli {

std::string flatten_options_help() {
  std::string h =
      "  --method NAME     flattening method (`unfurl surfaces` lists them)\n"
      "  --grid NUxNV      grid for built-in and formula surfaces (default: per surface)\n"
      "  --param k=v       surface parameter (built-in or formula), repeatable\n"
      "  --face K          CAD files: flatten face K only (0-based; `unfurl info FILE` lists them)\n"
      "  --join-faces G    CAD files: join faces into one piece each, welded along the edges they share\n"
      "                    and flattened by a mesh method (lscm, arap, flipfree, lae, ...): all (every\n"
      "                    set of faces connected by shared edges) or face numbers, groups separated by\n"
      "                    '/' (0,1,2 or 0,1/3,4); the faces are welded along one shared edge per pair\n"
      "                    (a spanning tree), the other shared edges stay seams and are reported\n" +
      std::string(kSurfaceHelp) + std::string(kUnitsHelp) +
      "  --curve SPEC      piece methods: initial curve of a piece, repeatable, in order: u=I (the\n"
      "                    curve C_I.), v=J (C_.J), optionally with an index range, e.g. v=5:10-40;\n"
      "                    on a mesh: v:I,J,K (a path of vertices, 0-based, consecutive ones joined by\n"
      "                    shortest edge paths; end on the first vertex to close it) or p:X,Y,Z/X,Y,Z\n"
      "                    (points in mm, each snapped to its nearest vertex, joined likewise) or\n"
      "                    CURVES.json:K (curve K, from 0, of a curves file drawn on this mesh, its\n"
      "                    points taken as p: takes points);\n"
      "                    or auto (the default when no curve is given: cover the rest automatically)\n"
      "  --threshold T     piece methods: --threshold-left and --threshold-right both T\n"
      "  --cuts CURVES.json  cut the mesh along the curves of the file (drawn on this mesh; a built-in or\n"
      "                    formula surface is cut as its grid's mesh, the one `unfurl sample --out X.obj`\n"
      "                    writes on the same --grid, and flattened by a mesh method) and\n"
      "                    flatten each piece with the method, so the seams lie on the curves; a closed\n"
      "                    curve separates, an open one ending inside the surface cuts a slit; the\n"
      "                    default method is then arap\n"
      "  --cut last-regions  shoe-last only: sole, interior and exterior side as three pieces\n"
      "  --region-methods A,B,C  with --cut last-regions, instead of --method: a piece method per\n"
      "                    region (sole, interior, exterior), e.g. geodesic,relax,relax (Bennis Fig. 14);\n"
      "                    each method option goes to the regions whose method reads it\n"
      "  --quiet           no progress bar (otherwise drawn on stderr, when it is a terminal, for\n"
      "                    flattenings of over a second)\n"
      "Method options (an option the chosen method does not read is an error):\n";
  const FlattenOptions defaults;
  auto lines = [&](const MethodOption& o) {
    return "    --" + o.name + " " + o.range_text() + "\n        " + o.help + " (default " + o.format(defaults) + ")\n";
  };
  std::string piece_methods, piece_lines;
  for (const MethodInfo& m : flatten_methods()) {
    if (!m.pieces) continue;
    piece_methods += (piece_methods.empty() ? "" : ", ") + m.name;
    if (piece_lines.empty())
      for (const MethodOption& o : m.options)
        if (o.piece) piece_lines += lines(o);
  }
  h += "  piece methods (" + piece_methods + "):\n" + piece_lines;
  for (const MethodInfo& m : flatten_methods()) {
    std::string own;
    for (const MethodOption& o : m.options)
      if (!o.piece) own += lines(o);
    if (!own.empty()) h += "  " + m.name + ":\n" + own;
  }
  return h;
}

std::vector<std::string> flatten_valued_flags() {
  std::vector<std::string> v = {"--method", "--grid",    "--units",          "--threshold", "--cut",
                                "--cuts",   "--surface", "--region-methods", "--domain", "--face",
                                "--join-faces"};
  for (const std::string& n : all_option_names()) v.push_back("--" + n);
  return v;
}
std::vector<std::string> flatten_repeated_flags() { return {"--param", "--curve"}; }
std::vector<std::string> flatten_switches() { return {"--quiet", "--strict"}; }

namespace {
// The options of the method(s) of the run: an option goes to the first of `methods` that reads it
// (their options of one name are one field of FlattenOptions); with one method, its own refusal.
FlattenOptions flatten_options(const ParsedArgs& a, const std::vector<const MethodInfo*>& methods) {
  FlattenOptions o;
  const MethodInfo& m = *methods.front();
  auto set = [&](const std::string& name, const std::string& text) {
    const MethodInfo* reader = methods.front();
    for (const MethodInfo* r : methods)
      if (r->option(name)) {
        reader = r;
        break;
      }
    try {
      set_method_option(*reader, name, text, o);
    } catch (const InvalidInput& e) {
      throw UsageError(e.what());
    }
  };
  if (auto t = a.value("--threshold")) {
    set("threshold-left", *t);
    set("threshold-right", *t);
  }
  for (const std::string& n : all_option_names())
    if (auto v = a.value("--" + n)) set(n, *v);
  const std::vector<std::string> curves = a.list("--curve");
  if (!curves.empty() && !m.pieces)
    throw UsageError("--curve: method " + m.name + " grows no pieces from initial curves");
  PiecesOptions& p = o.pieces;
  p.auto_cover = curves.empty();
  for (const std::string& c : curves) {
    InitialCurve curve;
    if (is_mesh_curve_text(c)) {
      try {
        p.mesh_curves.push_back(parse_mesh_curve(c));
      } catch (const InvalidInput& e) {
        throw UsageError(std::string("--curve: ") + e.what());
      }
    } else if (parse_curve(c, curve)) {
      p.curves.push_back(curve);
    } else {
      p.auto_cover = true;
    }
  }
  if (auto c = a.value("--cut"); c && *c != "last-regions") throw UsageError("--cut: '" + *c + "' is not last-regions");
  return o;
}


// Grid curves on a grid, mesh curves on a mesh (`mesh`: the one flattened, the cut one with --cuts),
// each mesh curve resolvable on it: else a usage error naming --curve.
void check_curves_fit_input(const InputSource& in, const TriMesh* mesh, const PiecesOptions& p) {
  if (in.grid && !p.mesh_curves.empty())
    throw UsageError("--curve " + describe_mesh_curve(p.mesh_curves.front()) +
                     ": vertex and point curves need a mesh file; on a built-in surface give u=I or v=J");
  if (in.mesh && !p.curves.empty())
    throw UsageError("--curve " + describe_curve(p.curves.front()) +
                     ": isoparametric curves need a built-in surface; on a mesh give v:I,J,... or p:X,Y,Z/X,Y,Z");
  if (!mesh || p.mesh_curves.empty()) return;
  const MeshGraph g = mesh_graph(*mesh);
  for (const MeshCurve& c : p.mesh_curves) {
    try {
      resolve_mesh_curve(g, c);
    } catch (const InvalidInput& e) {
      throw UsageError(std::string("--curve: ") + in.label + ": " + e.what());
    }
  }
}
}  // namespace

FlattenRun run_flatten(const ParsedArgs& a, const std::string& command, const std::string& default_method) {
  const std::string what = surface_argument(a, command);
  const std::optional<std::string> region_text = a.value("--region-methods");
  if (region_text && a.value("--method"))
    throw UsageError(command + ": --region-methods names the methods: give it instead of --method");
  if (region_text && !a.value("--cut")) throw UsageError(command + ": --region-methods needs --cut last-regions");
  LastRegionMethods regions;
  if (region_text) {
    try {
      regions = parse_last_region_methods(*region_text);
    } catch (const InvalidInput& e) {
      throw UsageError(std::string("--region-methods: ") + e.what());
    }
  }
  // The pieces of a cut have no parameter space, so catmull cannot flatten them: with --cuts the
  // default is arap, which gave the fewest pieces under the default threshold on the cut sphere (6,
  // against lscm's 8 and geodesic's 24).
  const std::string method =
      region_text ? regions[0] : a.value("--method").value_or(a.value("--cuts") ? kCutsDefaultMethod : default_method);
  std::vector<std::string> names;
  for (const MethodInfo& m : flatten_methods()) names.push_back(m.name);
  require_known("--method", "method", method, names);  // with a did-you-mean; then it is known
  const MethodInfo* info = &find_method(method);
  std::optional<std::pair<int, int>> grid;
  if (auto g = a.value("--grid")) grid = parse_grid(*g);
  std::vector<const MethodInfo*> readers = {info};
  if (region_text)
    for (const std::string& r : regions) {
      const MethodInfo* ri = &find_method(r);
      if (ri->bytes_per_vertex > info->bytes_per_vertex) info = ri;  // the memory estimate: the heaviest
      readers.push_back(ri);
    }
  FlattenOptions opts = flatten_options(a, readers);
  const auto params = parse_params(a.list("--param"));
  FlattenRun run;
  const std::optional<LengthUnit> units = units_flag(a);
  run.in = load_input(what, grid, params, units, a.value("--domain"), [&](int nu, int nv) {
    // refused before sampling when it cannot fit
    require_memory(estimate_flatten_bytes(static_cast<long long>(nu) * nv, *info),
                   command + ": " + what + " on a " + std::to_string(nu) + "x" + std::to_string(nv) + " grid with " +
                       method);
  });
  if (!run.in.note.empty()) std::cerr << "unfurl: note: " << run.in.label << ": " << run.in.note << "\n";
  for (const std::string& n : run.in.read_notes) std::cerr << "unfurl: warning: " << run.in.label << ": " << n << "\n";
  const std::optional<std::string> cuts = a.value("--cuts");
  if (cuts && (a.value("--cut") || region_text)) throw UsageError("--cuts: not with --cut last-regions");
  if (cuts && run.in.grid) {  // a sampled surface is cut as the mesh its curves were drawn on
    if (!opts.pieces.curves.empty())
      throw UsageError("--curve " + describe_curve(opts.pieces.curves.front()) + ": with --cuts the surface " + run.in.label +
                       " is cut as a mesh; give its initial curves as v:I,J,..., p:X,Y,Z/... or CURVES.json:K");
    for (const MethodInfo* r : readers)
      if (!r->on_mesh)
        throw UsageError("--cuts: the pieces of a cut surface are meshes, and " + r->name + " " + r->mesh_refusal);
    run.in.mesh = curve_mesh(run.in, "--cuts");
    run.in.grid.reset();  // the result is on the cut mesh, not on the grid: no exact fields, no Catmull view
  }
  if (run.in.mesh)
    for (MeshCurve& c : opts.pieces.mesh_curves)
      if (c.kind == MeshCurve::Kind::File) load_file_curve(c, *run.in.mesh);  // its places on the input
  if (cuts) {
    refuse_curves_on_cad(run.in, "--cuts " + *cuts);  // the one CAD check of --cuts: before the cut
    const SurfaceCurveSet set = read_surface_curves(*cuts);
    run.cut = cut_along_curves(*run.in.mesh, set, *cuts);
    run.cuts_file = *cuts;
  }
  check_curves_fit_input(run.in, run.cut ? &run.cut->mesh : run.in.mesh ? &*run.in.mesh : nullptr, opts.pieces);
  if (run.in.mesh)
    require_memory(estimate_flatten_bytes(run.in.mesh->num_vertices(), *info), run.in.label + ": " + method);
  const std::optional<std::string> face_flag = a.value("--face");
  if (face_flag && !run.in.cad) throw UsageError("--face applies to CAD files (.step, .stp, .iges, .igs) only, not to " + what);
  const std::optional<std::string> join_flag = a.value("--join-faces");
  if (join_flag && !run.in.cad)
    throw UsageError("--join-faces applies to CAD files (.step, .stp, .iges, .igs) only, not to " + what);
  if (join_flag && face_flag) throw UsageError("--join-faces and --face: give one (--face K flattens face K alone)");
  const std::optional<FaceGroups> join_groups = join_flag ? std::optional(parse_face_groups(*join_flag)) : std::nullopt;
  if (run.in.cad && (a.value("--cut") || !opts.pieces.mesh_curves.empty()))
    throw UsageError(command + ": " + what + ": --cuts, --cut and vertex curves need a mesh file, not a CAD file");
  const bool cut_last = a.value("--cut").has_value();
  if (cut_last && (!run.in.grid || run.in.grid->surface_name != "shoe-last"))
    throw UsageError(command + ": --cut last-regions applies to the shoe-last only");
  ProgressBar bar(command + " " + (region_text ? *region_text : method), progress_wanted(::isatty(STDERR_FILENO) == 1, a.has("--quiet")));
  opts.pieces.progress = bar.progress();
  opts.relax.progress = bar.progress();
  opts.arap.progress = bar.progress();
  opts.lae.progress = bar.progress();
  const auto t0 = std::chrono::steady_clock::now();
  if (run.in.cad) {
#ifdef UNFURL_HAVE_CAD
    CadFlattenOptions co{.grid = run.in.cad_grid, .faces = {}, .join = {}};
    if (face_flag) {
      const double k = parse_number(*face_flag, "--face");
      if (k < 0 || k != std::floor(k)) throw UsageError("--face: expected a face number 0, 1, 2, ...");
      co.faces = {static_cast<int>(k)};
    }
    if (join_groups) {
      co.join = join_groups->all ? connected_face_groups(*run.in.cad) : join_groups->groups;
      if (co.join.empty())
        throw InvalidInput(error_message(what, "--join-faces all: no two faces of the model share an edge"));
    }
    run.cad = flatten_cad(*run.in.cad, method, opts, co);
    run.result = run.cad->result;
#endif
  } else if (run.in.grid) {
    if (region_text) {
      run.result = flatten_last_regions(*run.in.grid, regions, opts);
    } else {
      run.result = cut_last ? flatten_last_regions(*run.in.grid, method, opts) : flatten_grid(*run.in.grid, method, opts);
    }
  } else {
    try {
      run.result = run.cut ? flatten_cut(*run.cut, method, opts) : flatten_mesh(*run.in.mesh, method, opts);
    } catch (const InvalidInput& e) {  // the method refuses this mesh: say which file
      throw InvalidInput(error_message(run.in.label, e.what()));
    } catch (const SolverError& e) {
      throw SolverError(error_message(run.in.label, e.what()));
    }
  }
  bar.finish();
  for (const std::string& n : run.in.read_notes) run.result.notes.push_back(run.in.label + ": " + n);
  run.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (run.in.grid) run.catmull = assembled_mesh(flatten_catmull(*run.in.grid));
  run.problems = check_flattening(run.result);
  for (const Problem& p : run.problems)
    if (p.kind == Problem::Kind::Empty)
      throw InvalidInput(error_message(run.in.label, method + " gave an empty result (no triangles): nothing to write"));
  return run;
}

const char* const kCutsDefaultMethod = "arap";

const char* const kStrictHelp =
    "  --strict          exit with code 3 when the result has a problem (flipped or degenerate\n"
    "                    triangles, overlapping pieces, a relaxation that diverged or did not\n"
    "                    converge, ...); the outputs are written all the same\n";

void warn_problems(const FlattenRun& run) {
  for (const Problem& p : run.problems) std::cerr << "unfurl: warning: " << run.in.label << ": " << p.text() << "\n";
}

int result_exit_code(const FlattenRun& run, bool strict) { return strict && !run.problems.empty() ? 3 : 0; }

}  // namespace unfurl::cli
