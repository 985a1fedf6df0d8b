#pragma once
/// What `unfurl flatten` and friends operate on: a built-in surface (sampled on a grid) or a mesh file.
#include <map>
#include <optional>
#include <string>

#include "core/mesh/tri_mesh.h"
#include "core/surface/sampled_grid.h"

namespace unfurl::cli {

struct InputSource {
  std::string label;                  ///< surface name or file path
  std::optional<SampledGrid> grid;    ///< set for built-in surfaces
  SurfacePtr surface;                 ///< the built-in surface (null for mesh files)
  std::optional<TriMesh> mesh;        ///< set for mesh files
};

/// A built-in name is sampled on `grid` (or its default grid) with `params`; anything else is read
/// as a mesh file (OBJ, OFF, glTF) and checked for out-of-range indices and non-finite coordinates.
/// --grid / --param given with a mesh file are a UsageError.
InputSource load_input(const std::string& what, const std::optional<std::pair<int, int>>& grid,
                       const std::map<std::string, double>& params);

}  // namespace unfurl::cli
