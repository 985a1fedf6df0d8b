#pragma once
/// Texture charts of a mesh with per-corner texture coordinates: the triangles joined across edges
/// whose two texture-coordinate indices are shared (a seam, where the indices differ, separates
/// charts). A flattening's pieces are its charts; for a mesh from another tool they are the islands
/// of its UV layout.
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
