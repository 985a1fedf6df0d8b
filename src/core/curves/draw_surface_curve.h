#pragma once
/// Drawing a curve on a mesh from picked points, as the initial curves of Lawonn 2014 (section 3.2.3)
/// are made: reference points on the surface joined by shortest paths (Dijkstra 1959 on the edges,
/// each leg an A* search that stops at its target: EdgePathSearch, shortest_edge_path.h).
/// The result is jagged; smooth_surface_curve.h smooths it.
#include <string>
#include <vector>

#include "core/curves/surface_curve.h"
#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

/// The curve through `picks` (points of g.mesh, at least 2; 3 distinct vertices for a closed curve):
/// each pick is replaced by a vertex of its face (the nearest corner of a face point, the nearer end
/// of an edge point) and consecutive vertices are joined by shortest edge paths (closed: the last back
/// to the first). The two ends of an open curve keep the picked point itself, joined to its vertex
/// inside its face. Consecutive repeats are dropped. Passes check_surface_curves.
/// Throws InvalidInput "pick K: ..." for a point that is not on the mesh, "picks K and K+1: not joined
/// by any path" for picks on different components, and "curve: ..." for too few distinct points.
SurfaceCurve draw_surface_curve(const MeshGraph& g, const std::vector<SurfacePoint>& picks, bool closed,
                                const std::string& name = "");

}  // namespace unfurl
