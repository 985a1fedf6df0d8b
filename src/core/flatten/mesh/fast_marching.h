#pragma once
/// Geodesic distance from a polyline on a triangle mesh by fast marching (Kimmel and Sethian 1998,
/// "Computing geodesic paths on manifolds", in its simplest form): vertices are fixed in the order of
/// their distance (Dijkstra's order); a vertex v of a face whose other two corners a, b are fixed gets
/// the planar wavefront's value through them, T(v) = T(a) + n . (v - a) in the face's own plane, n the
/// unit direction with n . (b - a) = T(b) - T(a) pointing to v's side, where the front's ray back from
/// v meets the side ab (else, and along every edge, T(a) + |av|: Dijkstra's update). On the
/// development of a developable mesh a straight front is then exact wherever the rays cross faces
/// through their sides, and a source side with T = 0 at both ends gives every vertex its distance to
/// that segment's line. First order on curved surfaces.
#include <Eigen/Core>
#include <vector>

#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

/// The distance from the vertices `sources` (T = 0; consecutive ones joined by an edge count as a
/// polyline source) over the faces with face_mask[f] != 0 (empty: every face), mm; +infinity where no
/// such face leads. Throws InvalidInput for a source outside the mesh or a mask of another size.
Eigen::VectorXd fast_marching_distance(const MeshGraph& g, const std::vector<int>& sources,
                                       const std::vector<unsigned char>& face_mask = {});

}  // namespace unfurl
