#include "cli/input_source.h"

#include <filesystem>

#include "cli/cli_args.h"
#include "cli/parse/did_you_mean.h"
#include "core/io/mesh_file.h"
#include "core/mesh/validate.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::cli {

const char* const kUnitsHelp =
    "  --units U         unit of the mesh file's coordinates: mm (default: the numbers are\n"
    "                    millimetres, as before), cm, m or in; they are multiplied by 1, 10, 1000 or\n"
    "                    25.4 on reading, since flat coordinates, scale bars and reports are in mm\n";

std::optional<LengthUnit> units_flag(const ParsedArgs& a) {
  if (auto u = a.value("--units")) return parse_length_unit(*u);
  return std::nullopt;
}

InputSource load_input(const std::string& what, const std::optional<std::pair<int, int>>& grid,
                       const std::map<std::string, double>& params, const std::optional<LengthUnit>& units) {
  InputSource in;
  in.label = what;
  if (is_builtin_surface(what)) {
    if (units)
      throw UsageError("--units applies to mesh files only: the built-in surface " + what + " is in millimetres");
    in.surface = make_builtin_surface(what, params);
    const auto [nu, nv] = grid ? *grid : builtin_default_grid(what);
    in.grid = sample_grid(*in.surface, nu, nv);
    return in;
  }
  std::error_code ec;
  if (mesh_file_extension(what).empty() && !std::filesystem::exists(what, ec))
    throw UsageError("unknown surface or mesh file '" + what + "'" + did_you_mean(what, builtin_surface_names()) +
                     " (surfaces: see unfurl surfaces; mesh files: .obj, .off, .gltf, .glb, .stl, .ply)");
  if (grid) throw UsageError("--grid applies to built-in surfaces only, not to the mesh file " + what);
  if (!params.empty()) throw UsageError("--param applies to built-in surfaces only, not to the mesh file " + what);
  in.units = units.value_or(LengthUnit::mm);
  in.mesh = read_mesh(what, {.gltf = {}, .units = in.units});
  require_valid_indices(*in.mesh, what);
  return in;
}

}  // namespace unfurl::cli
