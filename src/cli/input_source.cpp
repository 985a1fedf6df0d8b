#include "cli/input_source.h"

#include "cli/cli_args.h"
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
  if (grid) throw UsageError("--grid applies to built-in surfaces only, not to the mesh file " + what);
  if (!params.empty()) throw UsageError("--param applies to built-in surfaces only, not to the mesh file " + what);
  in.mesh = read_mesh(what);
  require_valid_indices(*in.mesh, what);
  return in;
}

}  // namespace unfurl::cli
