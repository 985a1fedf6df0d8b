#include <cstdio>
#include <iostream>
#include <string>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/input_source.h"
#include "cli/parse/output_file.h"
#include "core/curves/draw_surface_curve.h"
#include "core/curves/smooth_surface_curve.h"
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
    "                         [--max-iterations N] [--min-decrease X] [--units U] --out SMOOTH.json\n"
    "\n"
    "Curves on a mesh (Lawonn 2014, section 3.2), in the curves file of the README: points at vertices,\n"
    "on edges or inside faces, every segment inside one triangle.\n"
    "\n"
    "draw: the picked vertices (v:) or 3D points (p:, mm, each projected onto the nearest point of the\n"
    "surface) joined by shortest edge paths into one curve, open or --closed; the ends of an open curve\n"
    "stay where picked.\n"
    "\n"
    "smooth: every curve of the file smoothed on the mesh it was drawn on (its vertex_count must match):\n"
    "the geodesic curvature is lowered while every point stays on the surface and within\n"
    "--max-deviation mm of the initial curve (3D distance to the initial polyline). --balance in [0, 1)\n"
    "leans towards the initial curve (0: as smooth as the bound allows; default 0); --max-iterations\n"
    "bounds the sweeps (default 200); --min-decrease stops once 30 sweeps lowered the least turning by\n"
    "less than this share (default 1e-4; 0: until no point moves). Prints per curve the sweeps, why it\n"
    "stopped, the total turning and mean |k_g| before and after, and the deviation reached; problems\n"
    "(the iteration limit) are warnings. docs/curve_smoothing.md has the method.\n"
    "\n";

namespace {

int curve_draw(const ParsedArgs& a) {
  if (a.positional.size() != 2) throw UsageError("curve draw: expected one mesh file");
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
  const std::string& file = a.positional[1];
  const TriMesh m = read_mesh_warning(file, units_flag(a).value_or(LengthUnit::mm));
  const MeshGraph g = mesh_graph(m);
  std::vector<SurfacePoint> picks;
  if (mc.kind == MeshCurve::Kind::Vertices) {
    for (size_t k = 0; k < mc.vertices.size(); ++k) {
      if (mc.vertices[k] >= m.num_vertices())
        throw InvalidInput(error_message("--points", "vertex " + std::to_string(mc.vertices[k]) + " is outside " + file + "'s 0.." +
                                                         std::to_string(m.num_vertices() - 1)));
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
  message_stream(outputs) << "drew " << (set.curves[0].closed ? "a closed" : "an open") << " curve of " << set.curves[0].points.size()
                          << " points on " << file << " to " << *out << "\n";
  return 0;
}

int curve_smooth(const ParsedArgs& a) {
  if (a.positional.size() != 3) throw UsageError("curve smooth: expected a mesh file and a curves file");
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
  OutputSet outputs;
  outputs.declare("--out", *out, OutputKind::json);
  const std::string &file = a.positional[1], &curves = a.positional[2];
  const TriMesh m = read_mesh_warning(file, units_flag(a).value_or(LengthUnit::mm));
  SurfaceCurveSet set = read_surface_curves(curves);
  if (set.vertex_count != m.num_vertices())
    throw InvalidInput(error_message(curves, "drawn on a mesh of " + std::to_string(set.vertex_count) + " vertices, " + file + " has " +
                                                 std::to_string(m.num_vertices())));
  check_surface_curves(m, set, curves);
  const MeshGraph g = mesh_graph(m);
  std::ostream& msg = message_stream(outputs);
  for (size_t k = 0; k < set.curves.size(); ++k) {
    const SmoothCurveResult r = smooth_surface_curve(g, set.curves[k], o);
    char line[320];
    std::snprintf(line, sizeof line,
                  "curve %zu%s: %d sweeps (%s), points %zu -> %zu, turning %.4g -> %.4g rad, mean |k_g| %.4g -> %.4g /mm, "
                  "length %.4g -> %.4g mm, deviation %.4g mm of %.4g\n",
                  k, set.curves[k].name.empty() ? "" : (" (" + set.curves[k].name + ")").c_str(), r.iterations, smooth_stop_name(r.stop),
                  set.curves[k].points.size(), r.curve.points.size(), r.turning_before, r.turning_after, r.mean_kg_before, r.mean_kg_after,
                  r.length_before, r.length_after, r.max_deviation, o.max_deviation);
    msg << line;
    for (const std::string& p : r.problems) std::cerr << "unfurl: warning: " << curves << ": curve " << k << ": " << p << "\n";
    set.curves[k] = r.curve;
  }
  outputs.write(*out, surface_curves_text(set));
  outputs.commit();
  return 0;
}

}  // namespace

int cmd_curve(const Args& args) {
  const ParsedArgs a = parse_args(args,
                                  {{"--points", "--name", "--units", "--out", "--max-deviation", "--balance", "--max-iterations", "--min-decrease"},
                                   {},
                                   {"--closed"}},
                                  "curve");
  if (a.help) {
    std::cout << kCurveHelp << kUnitsHelp;
    return 0;
  }
  if (a.positional.empty()) throw UsageError("curve: expected draw or smooth (unfurl help curve)");
  const std::string& verb = a.positional[0];
  const bool draw = verb == "draw";
  if (!draw && verb != "smooth") throw UsageError("curve: unknown action '" + verb + "' (draw or smooth)");
  // A flag of the other action is a mistake, not silently ignored.
  for (const char* f : draw ? std::vector<const char*>{"--max-deviation", "--balance", "--max-iterations", "--min-decrease"}
                            : std::vector<const char*>{"--points", "--name", "--closed"})
    if (a.has(f)) throw UsageError(std::string(f) + ": not an option of curve " + verb);
  return draw ? curve_draw(a) : curve_smooth(a);
}

}  // namespace unfurl::cli
