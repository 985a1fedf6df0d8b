#include <iostream>

#include "cli/cad_report.h"
#include "cli/cli_args.h"
#include "core/error.h"
#include "cli/commands.h"
#include "cli/field_export.h"
#include "cli/flatten_run.h"
#include "cli/gltf_output.h"
#include "cli/pattern_output.h"
#include "cli/report_json.h"
#include "core/analysis/distortion.h"
#include "core/flatten/flatten_cut.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/io/mesh_file.h"

namespace unfurl::cli {

const char* const kFlattenHelp =
    "usage: unfurl flatten <surface-or-mesh-file> --method NAME [options] --out FILE.obj\n"
    "                      [--report FILE.json]\n"
    "\n"
    "Flattens a built-in or formula surface (sampled on the grid), the faces of a CAD file (STEP,\n"
    "IGES: face by face, one or more charts each, seams between faces reported) or a mesh file and\n"
    "writes the 3D positions (v) with the flat coordinates (vt, millimetres for distance-preserving\n"
    "methods);\n"
    "vertices on a seam get one vt per side. The report holds the method, counts, pieces, time and\n"
    "distortion.\n"
    "Mesh files carry no unit: their coordinates are millimetres unless --units says otherwise.\n"
    "The default method is catmull (with --cuts: arap).\n"
    "\n";

int cmd_flatten(const Args& args) {
  std::vector<std::string> valued = flatten_valued_flags();
  valued.insert(valued.end(), {"--out", "--report"});
  for (const std::string& f : field_export_flags()) valued.push_back(f);
  for (const std::string& f : pattern_valued_flags()) valued.push_back(f);
  for (const std::string& f : gltf_valued_flags()) valued.push_back(f);
  std::vector<std::string> switches = flatten_switches();
  for (const std::string& f : nest_switches()) switches.push_back(f);
  const ParsedArgs a = parse_args(args, {valued, flatten_repeated_flags(), switches}, "flatten");
  if (a.help) {
    std::cout << kFlattenHelp << flatten_options_help()
              << "  --out FILE        output mesh (.obj, or .gltf/.glb/.off by extension; OFF drops the vt;\n"
                 "                    - : OBJ on standard output)\n"
                 "  --report FILE     JSON report (fields in README.md; - : standard output)\n"
              << kGltfHelp << kPatternHelp << kNestHelp << kStrictHelp << kFieldExportHelp;
    return 0;
  }
  const auto out = a.value("--out");
  if (!out) throw UsageError("flatten: --out FILE is required");
  OutputSet outputs;  // every output checked before the work, committed together after it
  outputs.declare("--out", *out, OutputKind::mesh);
  check_gltf_flags(a, *out);
  if (auto rep = a.value("--report")) outputs.declare("--report", *rep, OutputKind::json);
  declare_field_outputs(a, outputs);
  declare_pattern_output(a, outputs);
  FlattenRun run = run_flatten(a, "flatten", "catmull");
  // The pattern's layout: the nesting on the sheet, which then is the layout of every output (mesh,
  // report, pattern); else room for the allowance, for the pattern only (the mesh's UVs do not depend
  // on a pattern option).
  std::optional<PatternLayout> laid;
  if (a.value("--pattern") || a.value("--report") || a.value("--sheet-width")) {
    try {
      laid = pattern_layout(run.result, pattern_layout_options(a));
    } catch (const InvalidInput& e) {
      throw InvalidInput(error_message(run.in.label, e.what()));
    }
  }
  const std::optional<NestResult> nest = laid ? laid->nest : std::nullopt;
  if (nest) {
    run.result = laid->flat;
    run.problems = check_flattening(run.result);
  }
  if (a.value("--report")) measure_charts(run.result);  // per-piece figures of the report
  const Flattening& f = run.result;
  const TriMesh mesh = assembled_mesh(f);
  const DistortionSummary s = summarize_distortion(unmirrored_mesh(f), {.normalise_area = !f.uv_scale_is_physical});
  warn_problems(run);
  const std::string ext = mesh_file_extension(*out);
  outputs.write(*out, ext == ".gltf" || ext == ".glb" ? gltf_output_bytes(f, a, *out) : mesh_output_bytes(mesh, *out));
  const std::optional<CutSeams> seams = run.cut ? std::optional(cut_seams(*run.cut, f)) : std::nullopt;
  if (seams && seams->open < seams->edges)
    std::cerr << "unfurl: warning: " << run.in.label << ": " << seams->edges - seams->open << " of "
              << seams->edges << " seam edges on the curves of " << run.cuts_file << " are not cut in the result\n";
  std::optional<Pattern> pattern;
  try {
    if (laid) pattern = pattern_if_asked(a, nest ? f : laid->flat, outputs);
  } catch (const InvalidInput& e) {
    throw InvalidInput(error_message(run.in.label, e.what()));
  }
  if (auto rep = a.value("--report")) {
    nlohmann::json j = flatten_report(f, run.in.label, run.in.units, run.time_ms, s, run.problems);
    if (run.cut) j["cuts"] = cuts_json(run.cuts_file, *run.cut, *seams);
    if (pattern) {
      j["seams"] = seams_json(*pattern);
      j["pattern_pieces"] = pattern_pieces_json(*pattern);
    }
    if (nest) j["nesting"] = nesting_json(*nest, nest_spacing(a));
    if (run.cad) j["cad"] = cad_json(*run.in.cad, *run.cad);
    write_json(outputs, *rep, j);
  }
  const FieldSource fields{&f, run.in.grid ? &*run.in.grid : nullptr, run.in.surface.get()};
  const std::vector<std::string> written = export_fields(a, fields, outputs);
  outputs.commit();
  std::ostream& msg = message_stream(outputs);
  for (const std::string& line : written) msg << line << "\n";
  if (run.cut)
    msg << "cut " << run.in.label << " along the " << run.cut->curve_vertices.size() << " curve(s) of " << run.cuts_file
        << " into " << run.cut->pieces.size() << " piece(s): " << seams->edges << " seam edges on the curves ("
        << seams->length_mm << " mm), " << seams->open << " of them open in the result\n";
  if (pattern && a.value("--pattern")) {
    msg << "pattern: " << pattern->pieces.size() << " piece(s), " << pattern->seams.size() << " seam(s) -> " << *a.value("--pattern") << "\n";
    for (const PatternSeam& seam : pattern->seams) msg << "  seam " << seam_text(*pattern, seam) << "\n";
  }
  if (nest)
    msg << "nested on a sheet " << nest->sheet_width_mm << " mm wide: " << nest->sheet_length_mm << " mm long, "
        << nest->used_percent << "% of it used"
        << (mirrored_pieces(*nest) ? ", " + std::to_string(mirrored_pieces(*nest)) + " piece(s) mirrored" : std::string())
        << "\n";
  if (run.cad) print_cad_summary(msg, *run.cad);
  msg << "flattened " << run.in.label << " with " << f.method << ": " << f.num_pieces << " piece(s), "
            << mesh.num_faces() << " triangles, " << run.time_ms << " ms; conformal distortion mean "
            << s.conformal.mean << ", edge-length error mean " << s.edge_length_error.mean << "; "
            << (run.problems.empty() ? std::string("no problem found") : std::to_string(run.problems.size()) + " problem(s)")
            << " -> " << *out << "\n";
  return result_exit_code(run, a.has("--strict"));
}

}  // namespace unfurl::cli
