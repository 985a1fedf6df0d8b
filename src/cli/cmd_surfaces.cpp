#include <iomanip>
#include <iostream>

#include "cli/cli_args.h"
#include "cli/commands.h"
#include "core/analysis/scalar_fields.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::cli {

const char* const kSurfacesHelp =
    "usage: unfurl surfaces\n"
    "\n"
    "Lists the built-in surfaces with their parameters (name, default, unit) and default grids,\n"
    "the flattening methods, and the scalar fields of heat maps and field export. Surfaces can also\n"
    "be typed as formulas (--surface 'x=F; y=F; z=F' --domain U0:U1,V0:V1) or read from a .surface\n"
    "file: docs/gallery/README.md has the syntax and ten examples.\n";

int cmd_surfaces(const Args& args) {
  const ParsedArgs a = parse_args(args, {}, "surfaces");
  if (a.help || !a.positional.empty()) {
    if (!a.help) throw UsageError("surfaces: takes no arguments");
    std::cout << kSurfacesHelp;
    return 0;
  }
  std::cout << "Built-in surfaces (lengths in mm, angles in degrees):\n";
  for (const std::string& name : builtin_surface_names()) {
    const auto [nu, nv] = builtin_default_grid(name);
    std::cout << "\n  " << name << " - " << builtin_surface_doc(name) << " (default grid " << nu << "x" << nv << ")\n";
    for (const SurfaceParamInfo& p : builtin_surface_params(name)) {
      std::cout << "    " << std::left << std::setw(14) << p.name << std::right << std::setw(8) << p.default_value
                << " " << std::left << std::setw(4) << p.unit << p.doc << "\n";
    }
  }
  std::cout << "\n  formulas - --surface 'x=F; y=F; z=F; NAME=F ...' --domain U0:U1,V0:V1, or a .surface file\n"
               "    (docs/gallery): F in u, v with + - * / ^, sin cos tan asin acos atan atan2 sinh cosh tanh\n"
               "    exp log sqrt abs, pi, e; NAME=F a parameter (--param NAME=VALUE); default grid 65x65\n";
  std::cout << "\nFlattening methods:\n";
  for (const MethodInfo& m : flatten_methods())
    std::cout << "  " << std::left << std::setw(12) << m.name << m.doc << "\n";
  std::cout << "\nFields (heat:<field>, --face-fields, --vertex-fields; name, location, range, colour scale):\n";
  for (const FieldInfo& f : scalar_fields())
    std::cout << "  " << std::left << std::setw(20) << f.name << std::setw(7)
              << (f.location == FieldLocation::face ? "face" : "vertex") << f.range << "; " << colormap_name(f.colormap)
              << "\n"
              << "      " << f.doc << "\n";
  return 0;
}

}  // namespace unfurl::cli
