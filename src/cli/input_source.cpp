#include "cli/input_source.h"

#include <filesystem>

#include "cli/cli_args.h"
#include "cli/parse/did_you_mean.h"
#include "core/io/mesh_file.h"
#include "core/mesh/validate.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::cli {

InputSource load_input(const std::string& what, const std::optional<std::pair<int, int>>& grid,
                       const std::map<std::string, double>& params) {
  InputSource in;
  in.label = what;
  if (is_builtin_surface(what)) {
    in.surface = make_builtin_surface(what, params);
    const auto [nu, nv] = grid ? *grid : builtin_default_grid(what);
    in.grid = sample_grid(*in.surface, nu, nv);
    return in;
  }
  std::error_code ec;
  if (mesh_file_extension(what).empty() && !std::filesystem::exists(what, ec))
    throw UsageError("unknown surface or mesh file '" + what + "'" + did_you_mean(what, builtin_surface_names()) +
                     " (surfaces: see unfurl surfaces; mesh files: .obj, .off, .gltf, .glb)");
  if (grid) throw UsageError("--grid applies to built-in surfaces only, not to the mesh file " + what);
  if (!params.empty()) throw UsageError("--param applies to built-in surfaces only, not to the mesh file " + what);
  in.mesh = read_mesh(what);
  require_valid_indices(*in.mesh, what);
  return in;
}

}  // namespace unfurl::cli
