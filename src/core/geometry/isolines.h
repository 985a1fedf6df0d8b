#pragma once
/// Isolines of a per-vertex scalar field by linear zero crossings on the edges
/// (Lawonn 2014, section 2.5.5).
#include <Eigen/Core>
#include <vector>

#include "core/mesh/topology.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// One connected isoline.
struct Polyline {
  std::vector<int> points;  ///< indices into IsolineResult::points, in order along the line
  bool closed = false;      ///< the last point joins the first
};

/// The level set phi = level as 3D segments and as chained polylines.
struct IsolineResult {
  MatrixX3d points;                 ///< #P x 3 crossings, at most one per mesh edge, mm
  Eigen::VectorXi point_edge;       ///< #P: the edge of edge_topology(mesh) each point lies on
  MatrixX2i segments;               ///< #S x 2 point indices, one segment per crossed triangle
  std::vector<Polyline> polylines;  ///< segments chained through shared points
};

/// Zero crossings of phi - level: a vertex counts as positive when phi >= level, and an edge whose
/// ends differ in sign holds the crossing p_a + t (p_b - p_a), t = phi_a' / (phi_a' - phi_b') with
/// phi' = phi - level (the linear interpolant's zero, the t of section 2.5.5). A triangle with two
/// crossed edges gives a segment joining them (a triangle has 0 or 2). Polylines follow segments
/// through shared edge points; on a manifold mesh each is closed or ends on the boundary.
/// Throws InvalidInput for a bad mesh (see mixed_voronoi_areas), phi of the wrong size or
/// non-finite, or a non-finite level.
IsolineResult isolines(const TriMesh& mesh, const Eigen::VectorXd& phi, double level = 0);

}  // namespace unfurl
