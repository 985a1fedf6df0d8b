#pragma once
/// The built-in surfaces by name with their documented parameters, as the command line and the
/// viewer offer them: cylinder, cone, hemisphere, sphere, torus, landscape, shoe-last.
#include <map>
#include <string>
#include <vector>

#include "core/surface/parametric_surface.h"

namespace unfurl {

struct SurfaceParamInfo {
  std::string name;
  double default_value;
  std::string unit;  ///< "mm", "deg" or "" (ratio)
  std::string doc;
};

/// Names of the built-in surfaces, in a stable order.
const std::vector<std::string>& builtin_surface_names();
bool is_builtin_surface(const std::string& name);
/// One-line description of a built-in surface.
std::string builtin_surface_doc(const std::string& name);
/// Parameters of a built-in surface with their defaults; throws InvalidInput for an unknown name.
std::vector<SurfaceParamInfo> builtin_surface_params(const std::string& name);
/// Builds a built-in surface; `params` overrides defaults by name. Throws InvalidInput naming the
/// surface and the parameter for an unknown surface, an unknown parameter or a value out of range.
SurfacePtr make_builtin_surface(const std::string& name, const std::map<std::string, double>& params = {});
/// Default grid size (nu, nv) for a built-in surface, chosen so its grid steps are about equal.
std::pair<int, int> builtin_default_grid(const std::string& name);

}  // namespace unfurl
