#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "core/io/mesh_file.h"
#include "core/mesh/validate.h"

namespace unfurl::cli {

const char* const kInfoHelp =
    "usage: unfurl info <mesh-file>\n"
    "\n"
    "Reads an OBJ, OFF, glTF or GLB mesh and prints its validation report: counts, index and\n"
    "coordinate errors, degenerate triangles, non-manifold edges and vertices, boundary loops,\n"
    "connected components, Euler characteristic and genus. Exit code 1 if the file cannot be read.\n";

int cmd_info(const Args& args) {
  const ParsedArgs a = parse_args(args, {}, "info");
  if (a.help) {
    std::cout << kInfoHelp;
    return 0;
  }
  if (a.positional.size() != 1) throw UsageError("info: expected one mesh file");
  const TriMesh m = read_mesh(a.positional[0]);
  std::cout << format_report(validate(m), a.positional[0]);
  return 0;
}

}  // namespace unfurl::cli
