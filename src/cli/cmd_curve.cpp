#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/input_source.h"
#include "cli/parse/did_you_mean.h"
#include "cli/parse/output_file.h"
#include "cli/parse/values.h"
#include "core/analysis/field_range.h"
#include "core/analysis/scalar_fields.h"
#include "core/curves/draw_surface_curve.h"
#include "core/curves/isoline_curves.h"
#include "core/curves/smooth_surface_curve.h"
#include "core/curves/surface_distance.h"
#include "core/curves/surface_projection.h"
#include "core/error.h"
#include "core/flatten/mesh/mesh_curve.h"
#include "core/io/mesh_file.h"
#include "core/io/surface_curves_json.h"

namespace unfurl::cli {

const char* const kCurveHelp =
    "usage: unfurl curve draw <mesh-file> --points v:I,J,...|p:X,Y,Z/X,Y,Z/... [--closed] [--name N]\n"
    "                         [--units U] --out CURVES.json\n"
    "       unfurl curve smooth <mesh-file> <curves.json> --max-deviation D [--balance B]\n"
    "                         [--max-iterations N] [--min-decrease X] [--monotone] [--free] [--units U]\n"
    "                         --out SMOOTH.json\n"
    "       unfurl curve isolines <mesh-file> --field F (--levels N | --values A,B,...)\n"
    "                         [--from v:I,J,...|p:X,Y,Z/...|CURVES.json:K] [--distance heat|edges]\n"
    "                         [--units U] --out CURVES.json\n"
    "       (each also on a surface: --surface S [--grid NUxNV] [--param k=v] [--domain D] in place\n"
    "       of <mesh-file>)\n"
    "\n"
    "Curves on a mesh (Lawonn 2014, section 3.2), in the curves file of the README: points at vertices,\n"
    "on edges or inside faces, every segment inside one triangle. On a built-in or formula surface the\n"
    "mesh is its grid's, coincident samples welded: the one `unfurl sample --out X.obj` writes on the\n"
    "same --grid, which `unfurl flatten --surface S --cuts` cuts.\n"
    "\n"
    "draw: the picked vertices (v:) or 3D points (p:, mm, each projected onto the nearest point of the\n"
    "surface) joined by shortest edge paths into one curve, open or --closed; the ends of an open curve\n"
    "stay where picked.\n"
    "\n"
    "smooth: every curve of the file smoothed on the mesh it was drawn on (its vertex_count must match):\n"
    "the geodesic curvature is lowered while every point stays on the surface and within\n"
    "--max-deviation mm of the initial curve (3D distance to the initial polyline). --balance in [0, 1)\n"
    "leans towards the initial curve (0: as smooth as the bound allows; default 0); --max-iterations\n"
    "bounds the steps (default 200); --min-decrease stops once 30 sweeps lowered the least turning by\n"
    "less than this share of the input's turning (default 1e-4; 0: until no point moves). The total\n"
    "turning never rises from step to step: a step is the first of up to 10 free sweeps whose total\n"
    "does not exceed the last step's, else a sweep of checked steps that each do not raise it.\n"
    "--monotone makes every step one sweep (one free sweep, else the checked one: slower, and it can\n"
    "stop at more turning); --free takes every sweep unchecked (the turning can rise; the sweep of\n"
    "least turning is returned).\n"
    "Prints per curve the sweeps run (and the steps they made), why it stopped, the total turning and\n"
    "mean |k_g| before and after, and the deviation reached; problems (the iteration limit) are\n"
    "warnings. docs/curve_smoothing.md has the method.\n"
    "\n"
    "isolines: the level sets of a vertex field as curves of the file (points on edges, closed where\n"
    "they close), which --cuts, curve smooth and the viewer read. --field is distance (the geodesic\n"
    "distance from --from: picked vertices, 3D points projected onto the surface, or curve K of a\n"
    "curves file; by the heat method of Crane et al. 2013 unless --distance edges asks for shortest\n"
    "edge paths) or a vertex field of the report (gauss, mean, k1, k2, point_class: discrete\n"
    "estimates, undefined on the boundary). --levels N takes N values in the middle of N equal bins of\n"
    "the field's range (distance: from 0 to its largest finite value; the others: the range without\n"
    "outliers, Tukey's fences), --values the given ones. Each curve is named FIELD=VALUE.\n"
    "\n";

namespace {

const char* const kCurveSurfaceHelp =
    "  --surface S       the surface instead of <mesh-file>: a built-in name, formulas or a .surface\n"
    "                    file, as in unfurl flatten (not a CAD file, whose faces share no vertices)\n"
    "  --grid NUxNV      the surface's grid (default: per surface); curves drawn on one grid are\n"
    "                    refused on another\n"
    "  --param k=v       surface parameter (built-in or formula), repeatable\n"
    "  --domain D        a formula's domain U0:U1,V0:V1\n";

// The surface of a curve action: the positional after the action or --surface S (not both), a mesh
// file or a sampled surface (its curve_mesh; --grid, --param, --domain as in flatten); `more` is the
// number of positionals the action takes after it.
struct CurveSurface {
  std::string label;
  TriMesh mesh;
  std::vector<std::string> rest;  ///< the positionals after the surface
};

CurveSurface curve_surface(const ParsedArgs& a, size_t more, const std::string& expected) {
  const std::string action = "curve " + a.positional[0];
  const auto flag = a.value("--surface");
  const size_t first = flag ? 1 : 2;
  if (a.positional.size() != first + more)
    throw UsageError(action + ": expected " +
                     (flag ? (more ? expected + " besides --surface" : "no argument besides --surface")
                           : "one mesh file (or --surface S)" + (more ? " and " + expected : std::string())));
  CurveSurface out;
  out.label = flag ? *flag : a.positional[1];
  out.rest.assign(a.positional.begin() + static_cast<std::ptrdiff_t>(first), a.positional.end());
  std::optional<std::pair<int, int>> grid;
  if (auto g = a.value("--grid")) grid = parse_grid(*g);
  const InputSource in =
      load_input(out.label, grid, parse_params(a.list("--param")), units_flag(a), a.value("--domain"));
  for (const std::string& n : in.read_notes) std::cerr << "unfurl: warning: " << in.label << ": " << n << "\n";
  if (!in.note.empty()) std::cerr << "unfurl: note: " << in.label << ": " << in.note << "\n";
  out.mesh = curve_mesh(in, action);
  out.label = in.label;
  return out;
}

int curve_draw(const ParsedArgs& a) {
  const CurveSurface surface = curve_surface(a, 0, "");
  const auto pts = a.value("--points");
  if (!pts) throw UsageError("curve draw: --points is required");
  const auto out = a.value("--out");
  if (!out) throw UsageError("curve draw: --out is required");
  OutputSet outputs;
  outputs.declare("--out", *out, OutputKind::json);
  MeshCurve mc;
  try {
    mc = parse_mesh_curve(*pts);
  } catch (const InvalidInput& e) {
    throw UsageError(std::string("--points: ") + e.what());
  }
  const std::string& file = surface.label;
  const TriMesh& m = surface.mesh;
  const MeshGraph g = mesh_graph(m);
  std::vector<SurfacePoint> picks;
  if (mc.kind == MeshCurve::Kind::Vertices) {
    for (size_t k = 0; k < mc.vertices.size(); ++k) {
      if (mc.vertices[k] >= m.num_vertices())
        throw InvalidInput(error_message("--points", "vertex " + std::to_string(mc.vertices[k]) + " is outside " +
                                                         file + "'s 0.." + std::to_string(m.num_vertices() - 1)));
      picks.push_back(SurfacePoint::at_vertex(mc.vertices[k]));
    }
  } else {
    const TriangleGrid grid = triangle_grid(m);
    for (const auto& x : mc.points) picks.push_back(project_to_surface(grid, x).point);
  }
  SurfaceCurveSet set;
  set.vertex_count = m.num_vertices();
  set.curves.push_back(draw_surface_curve(g, picks, a.has("--closed"), a.value("--name").value_or("")));
  outputs.write(*out, surface_curves_text(set));
  outputs.commit();
  message_stream(outputs) << "drew " << (set.curves[0].closed ? "a closed" : "an open") << " curve of "
                          << set.curves[0].points.size() << " points on " << file << " to " << *out << "\n";
  return 0;
}

int curve_smooth(const ParsedArgs& a) {
  const CurveSurface surface = curve_surface(a, 1, "a curves file");
  const auto out = a.value("--out");
  if (!out) throw UsageError("curve smooth: --out is required");
  SmoothCurveOptions o;
  const auto dev = a.value("--max-deviation");
  if (!dev) throw UsageError("curve smooth: --max-deviation is required");
  o.max_deviation = parse_number(*dev, "--max-deviation");
  if (!(o.max_deviation > 0)) throw UsageError("--max-deviation: must be a positive number of mm");
  if (auto b = a.value("--balance")) {
    o.balance = parse_number(*b, "--balance");
    if (!(o.balance >= 0 && o.balance < 1)) throw UsageError("--balance: must be in [0, 1)");
  }
  if (auto n = a.value("--max-iterations")) o.max_iterations = parse_integer(*n, "--max-iterations", 1, 1000000);
  if (auto d = a.value("--min-decrease")) {
    o.min_decrease = parse_number(*d, "--min-decrease");
    if (!(o.min_decrease >= 0)) throw UsageError("--min-decrease: must be >= 0");
  }
  o.monotone = a.has("--monotone");
  o.free = a.has("--free");
  if (o.monotone && o.free) throw UsageError("--monotone, --free: choose one");
  OutputSet outputs;
  outputs.declare("--out", *out, OutputKind::json);
  const std::string &file = surface.label, &curves = surface.rest[0];
  const TriMesh& m = surface.mesh;
  SurfaceCurveSet set = read_surface_curves(curves);
  if (set.vertex_count != m.num_vertices())
    throw InvalidInput(error_message(curves, "drawn on a mesh of " + std::to_string(set.vertex_count) + " vertices, " +
                                                 file + " has " + std::to_string(m.num_vertices())));
  check_surface_curves(m, set, curves);
  const MeshGraph g = mesh_graph(m);
  std::ostream& msg = message_stream(outputs);
  for (size_t k = 0; k < set.curves.size(); ++k) {
    const SmoothCurveResult r = smooth_surface_curve(g, set.curves[k], o);
    char line[320];
    std::snprintf(
        line, sizeof line,
        "curve %zu%s: %d sweeps (%s), points %zu -> %zu, turning %.4g -> %.4g rad, mean |k_g| %.4g -> %.4g /mm, "
        "length %.4g -> %.4g mm, deviation %.4g mm of %.4g%s\n",
        k, set.curves[k].name.empty() ? "" : (" (" + set.curves[k].name + ")").c_str(), r.sweeps,
        smooth_stop_name(r.stop), set.curves[k].points.size(), r.curve.points.size(), r.turning_before, r.turning_after,
        r.mean_kg_before, r.mean_kg_after, r.length_before, r.length_after, r.max_deviation, o.max_deviation,
        r.sweeps != r.iterations ? (", in " + std::to_string(r.iterations) + " steps").c_str() : "");
    msg << line;
    for (const std::string& p : r.problems)
      std::cerr << "unfurl: warning: " << curves << ": curve " << k << ": " << p << "\n";
    set.curves[k] = r.curve;
  }
  outputs.write(*out, surface_curves_text(set));
  outputs.commit();
  return 0;
}

// "A,B,C": finite numbers, at least one.
std::vector<double> parse_number_list(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    out.push_back(
        parse_number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), flag));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// The surface points of --from on mesh m (read from its file for FILE:K).
std::vector<SurfacePoint> distance_sources(const std::string& text, const TriMesh& m, const std::string& file) {
  MeshCurve mc;
  try {
    // One vertex (v:I) is a source too; a curve needs two.
    const bool one = text.size() > 2 && text.rfind("v:", 0) == 0 && text.find(',') == std::string::npos;
    mc = parse_mesh_curve(one ? text + "," + text.substr(2) : text);
  } catch (const InvalidInput& e) {
    throw UsageError(std::string("--from: ") + e.what());
  }
  std::vector<SurfacePoint> out;
  if (mc.kind == MeshCurve::Kind::Vertices) {
    for (int v : mc.vertices) {
      if (v >= m.num_vertices())
        throw InvalidInput(error_message("--from", "vertex " + std::to_string(v) + " is outside " + file + "'s 0.." +
                                                       std::to_string(m.num_vertices() - 1)));
      out.push_back(SurfacePoint::at_vertex(v));
    }
  } else if (mc.kind == MeshCurve::Kind::Points) {
    const TriangleGrid grid = triangle_grid(m);
    for (const auto& x : mc.points) out.push_back(project_to_surface(grid, x).point);
  } else {
    const SurfaceCurveSet set = read_surface_curves(mc.file);
    if (set.vertex_count != m.num_vertices())
      throw InvalidInput(error_message(mc.file, "drawn on a mesh of " + std::to_string(set.vertex_count) +
                                                    " vertices, " + file + " has " + std::to_string(m.num_vertices())));
    check_surface_curves(m, set, mc.file);
    if (mc.index >= static_cast<int>(set.curves.size()))
      throw InvalidInput(error_message(
          mc.file, "has no curve " + std::to_string(mc.index) + " (it has " + std::to_string(set.curves.size()) + ")"));
    out = set.curves[static_cast<size_t>(mc.index)].points;
  }
  return out;
}

int curve_isolines(const ParsedArgs& a) {
  const CurveSurface surface = curve_surface(a, 0, "");
  const auto out = a.value("--out");
  if (!out) throw UsageError("curve isolines: --out is required");
  const auto field = a.value("--field");
  if (!field) throw UsageError("curve isolines: --field is required");
  require_known("--field", "vertex field", *field, isoline_field_names());
  const auto levels = a.value("--levels"), values = a.value("--values");
  if (!levels == !values) throw UsageError("curve isolines: give one of --levels N and --values A,B,...");
  const bool distance = *field == kDistanceField;
  if (distance != a.has("--from"))
    throw UsageError(distance ? "curve isolines: --field distance needs --from" : "--from: only with --field distance");
  if (!distance && a.has("--distance")) throw UsageError("--distance: only with --field distance");
  DistanceMethod method = DistanceMethod::heat;
  if (auto d = a.value("--distance")) {
    require_known("--distance", "distance method", *d, {"heat", "edges"});
    method = *d == "heat" ? DistanceMethod::heat : DistanceMethod::edges;
  }
  std::vector<double> wanted;
  int count = 0;
  if (levels) count = parse_integer(*levels, "--levels", 1, 1000);
  if (values) wanted = parse_number_list(*values, "--values");
  OutputSet outputs;
  outputs.declare("--out", *out, OutputKind::json);
  const std::string& file = surface.label;
  const TriMesh& m = surface.mesh;
  Eigen::VectorXd phi;
  if (distance) {
    const MeshGraph g = mesh_graph(m);
    phi = surface_distance(g, distance_sources(*a.value("--from"), m, file), method);
  } else {
    phi = mesh_vertex_field(*field, m);
  }
  if (count > 0) {
    double lo = 0, hi = 0;
    if (distance) {
      for (Eigen::Index v = 0; v < phi.size(); ++v)
        if (std::isfinite(phi[v])) hi = std::max(hi, phi[v]);
    } else {
      const FieldRange r = robust_range(phi, Eigen::VectorXd());
      lo = r.min, hi = r.max;
    }
    wanted = isoline_levels(lo, hi, count);
  }
  const SurfaceCurveSet set = isoline_curves(m, phi, wanted, *field);
  outputs.write(*out, surface_curves_text(set));
  outputs.commit();
  size_t closed = 0;
  for (const SurfaceCurve& c : set.curves) closed += c.closed;
  message_stream(outputs) << "wrote " << set.curves.size() << " curves (" << closed << " closed) at " << wanted.size()
                          << " levels of " << *field
                          << (distance ? std::string(" (") + distance_method_name(method) + ")" : std::string())
                          << " on " << file << " to " << *out << "\n";
  return 0;
}

}  // namespace

int cmd_curve(const Args& args) {
  const ParsedArgs a = parse_args(
      args,
      {{"--points", "--name", "--units", "--out", "--max-deviation", "--balance", "--max-iterations", "--min-decrease",
        "--field", "--levels", "--values", "--from", "--distance", "--surface", "--grid", "--domain"},
       {"--param"},
       {"--closed", "--monotone", "--free"}},
      "curve");
  if (a.help) {
    std::cout << kCurveHelp << kCurveSurfaceHelp << kUnitsHelp;
    return 0;
  }
  if (a.positional.empty()) throw UsageError("curve: expected draw, smooth or isolines (unfurl help curve)");
  const std::string& verb = a.positional[0];
  if (verb != "draw" && verb != "smooth" && verb != "isolines")
    throw UsageError("curve: unknown action '" + verb + "' (draw, smooth or isolines)");
  // A flag of another action is a mistake, not silently ignored.
  const std::vector<std::string> own =
      verb == "draw"     ? std::vector<std::string>{"--points", "--name", "--closed"}
      : verb == "smooth" ? std::vector<std::string>{"--max-deviation", "--balance",  "--max-iterations",
                                                    "--min-decrease",  "--monotone", "--free"}
                         : std::vector<std::string>{"--field", "--levels", "--values", "--from", "--distance"};
  for (const char* f :
       {"--points", "--name", "--closed", "--max-deviation", "--balance", "--max-iterations", "--min-decrease",
        "--monotone", "--free", "--field", "--levels", "--values", "--from", "--distance"})
    if (a.has(f) && std::find(own.begin(), own.end(), f) == own.end())
      throw UsageError(std::string(f) + ": not an option of curve " + verb);
  if (verb == "draw") return curve_draw(a);
  if (verb == "smooth") return curve_smooth(a);
  return curve_isolines(a);
}

}  // namespace unfurl::cli
