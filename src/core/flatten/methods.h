#pragma once
/// The flattening methods by name, for the command line and the viewer: one entry point for a
/// sampled grid and one for a triangle mesh, each dispatching to the method's own function.
#include <string>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

struct MethodInfo {
  std::string name;
  std::string doc;
  bool grids = false;   ///< works on sampled parametric surfaces
  bool meshes = false;  ///< works on triangle meshes
};

/// Every method the core has, in a stable order.
const std::vector<MethodInfo>& flatten_methods();
/// Throws InvalidInput naming the method and listing the known ones if `name` is unknown.
const MethodInfo& find_method(const std::string& name);

/// Flattens a sampled surface with the named method.
Flattening flatten_grid(const SampledGrid& g, const std::string& method);
/// Flattens a triangle mesh with the named method. `catmull` on a mesh takes the mesh's own texture
/// coordinates as its parameter space (InvalidInput if it has none).
Flattening flatten_mesh(const TriMesh& m, const std::string& method);

}  // namespace unfurl
