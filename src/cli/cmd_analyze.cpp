#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/field_export.h"
#include "cli/input_source.h"
#include "cli/parse/output_file.h"
#include "cli/report_json.h"
#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/cad/flatten_cad.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/grid/catmull.h"
#include "core/io/mesh_file.h"
#include "core/mesh/uv_charts.h"
#include "core/mesh/validate.h"

namespace unfurl::cli {

const char* const kAnalyzeHelp =
    "usage: unfurl analyze <mesh-with-uv | surface | CAD file> [--scale area|physical] [--units U]\n"
    "                      [--json] [--charts N] [--face-fields FILE.csv] [--vertex-fields FILE.csv]\n"
    "                      [--grid NUxNV] [--param k=v] [--domain D]\n"
    "\n"
    "Measures the flattening given by a mesh's texture coordinates (OBJ vt, glTF TEXCOORD_0), made by\n"
    "unfurl or any other tool, with the same code as `unfurl flatten --report`: the Azariadis indices\n"
    "(d_p, d_q, homogeneity h_p, h_q, h, aspect ratio r), the conformal, area, isometric and\n"
    "symmetric Dirichlet distortion, the edge-length error, flipped and degenerate triangles, for the\n"
    "whole mesh and for each texture chart (UV island). Prints a table, or the JSON object with --json.\n"
    "A built-in or formula surface (or a .surface file) is measured by its own parameterisation,\n"
    "(u,v) as flat coordinates (Catmull's mapping) on its grid; a CAD file the same face by face\n"
    "(one chart per face, trimmed faces clipped to their trim).\n"
    "\n"
    "  --scale S         area (default): one global scale makes flat area equal surface area, for\n"
    "                    UVs in arbitrary units (e.g. [0,1]); physical: UVs are lengths in the\n"
    "                    unit of the positions (--units)\n"
    "  --units U         unit of the file's positions (and, with --scale physical, its UVs): mm\n"
    "                    (default: the numbers are millimetres, as before), cm, m or in; multiplied\n"
    "                    by 1, 10, 1000 or 25.4 on reading, since the report is in mm\n"
    "  --json            print JSON (fields as in the report of unfurl flatten) instead of a table\n"
    "  --charts N        list at most N charts in the table (default 20; all in JSON)\n";

namespace {

void print_table(std::ostream& out, const std::string& file, const TriMesh& m, const DistortionSummary& s,
                 const std::vector<DistortionSummary>& charts, int max_charts) {
  char line[512];
  out << file << ": " << m.num_vertices() << " vertices, " << m.num_faces() << " triangles, " << m.UV.rows()
      << " texture coordinates, " << charts.size() << " chart(s)\n";
  out << "scale: " << s.scale_rule << " (uv x " << s.uv_scale << "), surface area " << s.area3d
      << " mm^2, flat area " << s.area_flat << " mm^2\n\n";
  std::snprintf(line, sizeof line, "%-8s %7s %8s %8s %8s %8s %9s %9s %9s %9s %9s %7s %5s\n", "chart", "tris", "h_p",
                "h_q", "h", "r", "conf.mean", "conf.max", "area.mean", "area.max", "edge.err", "flipped", "degen");
  out << line;
  auto row = [&](const std::string& name, const DistortionSummary& d) {
    if (d.triangles == d.degenerate) {  // nothing measurable: no index is defined
      std::snprintf(line, sizeof line, "%-8s %7d %8s %8s %8s %8s %9s %9s %9s %9s %9s %7d %5d\n", name.c_str(),
                    d.triangles, "-", "-", "-", "-", "-", "-", "-", "-", "-", d.flipped, d.degenerate);
      out << line;
      return;
    }
    std::snprintf(line, sizeof line, "%-8s %7d %8.4f %8.4f %8.4f %8.4f %9.4f %9.4f %9.4f %9.4f %9.4f %7d %5d\n",
                  name.c_str(), d.triangles, d.homogeneity_p, d.homogeneity_q, d.homogeneity, d.aspect_ratio,
                  d.conformal.mean, d.conformal.max, d.area.mean, d.area.max, d.edge_length_error.mean, d.flipped,
                  d.degenerate);
    out << line;
  };
  row("all", s);
  const int shown = std::min(static_cast<int>(charts.size()), max_charts);
  for (int k = 0; k < shown; ++k) row(std::to_string(k), charts[static_cast<size_t>(k)]);
  if (shown < static_cast<int>(charts.size()))
    out << "... " << charts.size() - static_cast<size_t>(shown) << " more chart(s) (--charts N, or --json)\n";
  out << "\nh_p = min/max d_p, h_q = min/max d_q, h = min/max d_p d_q (eq. 36), r = min d_p / max d_q (eq. 37);\n"
         "conformal = d_p/d_q, area = max(d_p d_q, 1/(d_p d_q)), both area-weighted means and maxima.\n";
}

}  // namespace

int cmd_analyze(const Args& args) {
  std::vector<std::string> valued = {"--scale", "--charts", "--units", "--surface", "--grid", "--domain"};
  for (const std::string& f : field_export_flags()) valued.push_back(f);
  const ParsedArgs a = parse_args(args, {valued, {"--param"}, {"--json"}}, "analyze");
  if (a.help) {
    std::cout << kAnalyzeHelp << kFieldExportHelp;
    return 0;
  }
  if (a.positional.size() + (a.value("--surface") ? 1 : 0) != 1)
    throw UsageError("analyze: expected one mesh file, surface or CAD file");
  const std::string scale = a.value("--scale").value_or("area");
  if (scale != "area" && scale != "physical")
    throw UsageError("--scale: '" + scale + "' is not area or physical");
  int max_charts = 20;
  if (auto c = a.value("--charts")) {
    const double v = parse_number(*c, "--charts");
    if (v < 0 || v != static_cast<int>(v)) throw UsageError("--charts: expected a whole number >= 0");
    max_charts = static_cast<int>(v);
  }
  const std::string file = surface_argument(a, "analyze");
  OutputSet outputs;
  declare_field_outputs(a, outputs);
  if (a.has("--json") && outputs.uses_stdout())
    throw UsageError("analyze: --json prints to standard output; give the field files a name");
  const LengthUnit units = units_flag(a).value_or(default_length_unit(file));
  TriMesh m;
  if (source_kind(file) != SourceKind::mesh_file) {  // a surface: its (u,v) parameterisation is the map
    std::optional<std::pair<int, int>> grid;
    if (auto g = a.value("--grid")) grid = parse_grid(*g);
    const InputSource in = load_input(file, grid, parse_params(a.list("--param")), units_flag(a), a.value("--domain"));
#ifdef UNFURL_HAVE_CAD
    if (in.cad) m = assembled_mesh(flatten_cad(*in.cad, "catmull", {}, {.grid = in.cad_grid, .faces = {}, .join = {}}).result);
#endif
    if (in.grid) m = assembled_mesh(flatten_catmull(*in.grid));
  } else {
    if (a.value("--grid") || !a.list("--param").empty() || a.value("--domain"))
      throw UsageError("--grid, --param and --domain apply to surfaces, not to the mesh file " + file);
    m = read_mesh_warning(file, units);
    m.UV *= millimetres_per_unit(units);  // lengths in the file's unit, like the positions
  }
  require_valid_indices(m, file);
  if (!m.has_uv()) throw InvalidInput(error_message(file, "has no texture coordinates to measure (OBJ vt, glTF TEXCOORD_0)"));
  if (!m.UV.allFinite()) throw InvalidInput(error_message(file, "texture coordinates are not all finite"));
  const UvCharts charts = uv_charts(m);
  const DistortionOptions opts{.normalise_area = scale == "area"};
  const DistortionSummary s = summarize_distortion(m, opts);
  const std::vector<DistortionSummary> per_chart = summarize_pieces(m, charts.chart, charts.count, opts);

  // The file's mesh as one chart (its UVs as they are); the piece field reads its UV charts.
  Flattening f = single_chart_flattening("file", m, scale == "physical");
  f.piece = charts.chart;
  f.num_pieces = charts.count;
  const std::vector<std::string> written = export_fields(a, FieldSource{&f, nullptr, nullptr}, outputs);
  outputs.commit();
  if (a.has("--json")) {
    nlohmann::json j = {{"input", file},
                        {"input_units", length_unit_name(units)},
                        {"vertices", m.num_vertices()},
                        {"triangles", m.num_faces()},
                        {"texture_coordinates", m.UV.rows()},
                        {"charts", charts.count},
                        {"distortion", distortion_json(s)}};
    nlohmann::json list = nlohmann::json::array();
    for (int k = 0; k < charts.count; ++k)
      list.push_back({{"index", k}, {"distortion", distortion_json(per_chart[static_cast<size_t>(k)])}});
    j["chart_details"] = std::move(list);
    std::cout << j.dump(2) << "\n";
    for (const std::string& line : written) std::cerr << line << "\n";
  } else {
    std::ostream& msg = message_stream(outputs);
    print_table(msg, file, m, s, per_chart, max_charts);
    for (const std::string& line : written) msg << line << "\n";
  }
  return 0;
}

}  // namespace unfurl::cli
