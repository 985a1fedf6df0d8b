#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "cli/input_source.h"
#include "core/io/mesh_file.h"
#include "core/mesh/validate.h"

namespace unfurl::cli {

const char* const kInfoHelp =
    "usage: unfurl info <mesh-file> [--units U]\n"
    "\n"
    "Reads an OBJ, OFF, glTF, GLB, STL or PLY mesh and prints its validation report: counts, index and\n"
    "coordinate errors, degenerate triangles, non-manifold edges and vertices, boundary loops,\n"
    "connected components, Euler characteristic and genus, and the size of its bounding box in mm.\n"
    "Exit code 1 if the file cannot be read.\n"
    "\n";

int cmd_info(const Args& args) {
  const ParsedArgs a = parse_args(args, {{"--units"}, {}, {}}, "info");
  if (a.help) {
    std::cout << kInfoHelp << kUnitsHelp;
    return 0;
  }
  if (a.positional.size() != 1) throw UsageError("info: expected one mesh file");
  const LengthUnit units = units_flag(a).value_or(LengthUnit::mm);
  const TriMesh m = read_mesh_warning(a.positional[0], units);
  const ValidationReport r = validate(m);
  std::cout << format_report(r, a.positional[0]);
  if (r.non_finite_vertices.empty() && m.num_vertices() > 0) {
    const Eigen::RowVector3d size = m.V.colwise().maxCoeff() - m.V.colwise().minCoeff();
    std::cout << "  size: " << size(0) << " x " << size(1) << " x " << size(2) << " mm (coordinates read in "
              << length_unit_name(units) << ")\n";
  }
  return 0;
}

}  // namespace unfurl::cli
