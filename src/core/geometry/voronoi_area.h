#pragma once
/// Mixed Voronoi areas of Meyer, Desbrun, Schroeder and Barr (2003), the vertex areas used by the
/// curvature estimates and the weights of Algorithm 1 (Lawonn 2014, section 2.5).
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Per-corner and per-vertex mixed Voronoi areas, mm^2.
struct VoronoiAreas {
  MatrixX3d corner;        ///< #F x 3: share of face f given to its corner k (the three sum to its area)
  Eigen::VectorXd vertex;  ///< #V: sum of the corner shares of each vertex (0 for a vertex in no face)
};

/// Mixed Voronoi areas (Meyer et al. 2003, Fig. 4): in a non-obtuse triangle the corner at P gets
/// the Voronoi share (|PR|^2 cot Q + |PQ|^2 cot R) / 8; in an obtuse triangle the obtuse corner gets
/// half the area and the other two a quarter each. The corner shares tile the surface exactly.
/// Throws InvalidInput for an empty mesh, non-finite coordinates, an index out of range or a
/// degenerate triangle.
VoronoiAreas mixed_voronoi_areas(const TriMesh& mesh);

}  // namespace unfurl
