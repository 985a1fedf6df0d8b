#pragma once
/// The flattening methods by name, for the command line and the viewer: one entry point for a
/// sampled grid and one for a triangle mesh, each dispatching to the method's own function.
#include <cstdint>
#include <string>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/flatten/grid/pieces.h"
#include "core/flatten/grid/relax.h"
#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

struct MethodInfo {
  std::string name;
  std::string doc;
  bool grids = false;   ///< works on sampled parametric surfaces
  bool meshes = false;  ///< works on triangle meshes
  bool pieces = false;  ///< grows pieces around initial curves (takes curves and thresholds)
};

/// Every method the core has, in a stable order.
const std::vector<MethodInfo>& flatten_methods();
/// Throws InvalidInput naming the method and listing the known ones if `name` is unknown.
const MethodInfo& find_method(const std::string& name);

/// Options of flatten_grid: the piece driver's (curves, thresholds, automatic rule, part) and the
/// relaxation's (method relax only).
struct FlattenOptions {
  PiecesOptions pieces;
  RelaxOptions relax;
};

/// The identity of the options that change a grid method's charts (the relaxation's), for chart ids.
std::uint64_t options_identity(const FlattenOptions& opts);

/// The piece developer of a grid method (revolution, geodesic, relax); InvalidInput otherwise.
DevelopFn develop_function(const std::string& method, const RelaxOptions& relax = {});
/// A cheaper developer growing the same pieces (relax: its development without relaxation).
DevelopFn probe_function(const std::string& method);

/// Flattens a sampled surface with the named method (catmull ignores the piece options).
Flattening flatten_grid(const SampledGrid& g, const std::string& method, const FlattenOptions& opts = {});
/// Flattens a triangle mesh with the named method. `catmull` on a mesh takes the mesh's own texture
/// coordinates as its parameter space (InvalidInput if it has none); grid-only methods throw
/// InvalidInput naming the method.
Flattening flatten_mesh(const TriMesh& m, const std::string& method);

}  // namespace unfurl
