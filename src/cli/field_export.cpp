#include "cli/field_export.h"

#include "core/io/field_csv.h"

namespace unfurl::cli {

std::vector<std::string> field_export_flags() { return {"--face-fields", "--vertex-fields"}; }

const char* const kFieldExportHelp =
    "  --face-fields F   CSV of the per-triangle fields (conformal, area, ...; README.md, \"Fields\")\n"
    "  --vertex-fields F CSV of the per-vertex fields (gauss, mean, k1, k2, point_class: exact on\n"
    "                    built-in and formula surfaces, discrete estimates on meshes, nan on mesh\n"
    "                    boundaries)\n";

void declare_field_outputs(const ParsedArgs& a, OutputSet& outputs) {
  for (const std::string& flag : field_export_flags())
    if (auto path = a.value(flag)) outputs.declare(flag, *path, OutputKind::csv);
}

std::vector<std::string> export_fields(const ParsedArgs& a, const FieldSource& src, OutputSet& outputs) {
  std::vector<std::string> lines;
  auto one = [&](const char* flag, FieldLocation loc, const char* index_name) {
    const auto path = a.value(flag);
    if (!path) return;
    const std::vector<std::string> names = available_fields(src, loc);
    std::vector<Eigen::VectorXd> columns;
    for (const std::string& n : names) columns.push_back(compute_field(n, src));
    outputs.write(*path, fields_csv_text(*path, index_name, names, columns));
    std::string line = "wrote " + *path + ":";
    for (const std::string& n : names) line += " " + n;
    if (names.empty()) line += " (no field available at this location)";
    lines.push_back(line);
  };
  one("--face-fields", FieldLocation::face, "face");
  one("--vertex-fields", FieldLocation::vertex, "vertex");
  return lines;
}

}  // namespace unfurl::cli
