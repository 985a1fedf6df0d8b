#pragma once
/// A uniform grid of cells over a mesh's bounding box, each cell listing the triangles whose bounding
/// boxes meet it: the acceleration structure of closest-point projection (surface_projection.h) and
/// of ray picking (ray_pick.h). About one triangle per cell on average; built in O(#F).
#include <Eigen/Core>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct TriangleGrid {
  const TriMesh* mesh = nullptr;  ///< not owned; must outlive the grid
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();  ///< the box's lower corner, mm
  double h = 1;                                  ///< cell edge length, mm
  Eigen::Vector3i n = Eigen::Vector3i::Ones();   ///< cells along x, y, z (each >= 1)
  std::vector<int> start;                        ///< n.prod() + 1 offsets into faces (CSR)
  std::vector<int> faces;                        ///< the triangles of each cell

  /// The cell holding x, its coordinates clamped into the grid.
  Eigen::Vector3i cell_of(const Eigen::Vector3d& x) const;
  /// The linear index of cell c (each coordinate in range).
  int index(const Eigen::Vector3i& c) const { return (c.z() * n.y() + c.y()) * n.x() + c.x(); }
};

/// The grid over `mesh` (kept by pointer), with cells of edge h = (volume of the box / #F)^(1/3),
/// widened so that no axis has more than 1024 cells. Throws InvalidInput for a mesh without faces,
/// an index out of range or non-finite coordinates.
TriangleGrid triangle_grid(const TriMesh& mesh);

}  // namespace unfurl
