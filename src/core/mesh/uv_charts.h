#pragma once
/// Texture charts of a mesh with per-corner texture coordinates: the triangles joined across edges
/// whose two texture-coordinate indices are shared (a seam, where the indices differ, separates
/// charts). A flattening's pieces are its charts; for a mesh from another tool they are the islands
/// of its UV layout. This is the one definition of a chart in the project (the renderer's default
/// piece ids are these charts).
///
/// Why edges and not corners: across an edge whose two UV corners are shared the texture is
/// continuous, so the two triangles are one rigid piece of the flat pattern. Two triangles that share
/// only one UV corner (a cut ending at a vertex, a layout pinched at a point) share no edge in the
/// plane: a flattening may turn each about that point on its own, and they are laid out, packed and
/// cut out as separate pieces. Joining by shared corner would merge them into one island.
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct UvCharts {
  Eigen::VectorXi chart;  ///< #F chart index of each triangle, numbered by first triangle
  int count = 0;
};

/// The charts of `mesh`. Throws InvalidInput if it has no per-corner texture coordinates or a
/// texture-coordinate index is out of range.
UvCharts uv_charts(const TriMesh& mesh);

}  // namespace unfurl
