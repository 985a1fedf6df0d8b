#pragma once
/// The geodesic distance of every vertex from points on the surface (a curve's points, picked
/// vertices): by the heat method (Crane, Weischedel and Wardetzky 2013; geometry/heat_geodesic.h) or
/// along shortest edge paths (Dijkstra, the discrete distance the mesh growth uses).
#include <Eigen/Core>
#include <vector>

#include "core/curves/surface_curve.h"
#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

/// How surface_distance measures.
enum class DistanceMethod {
  /// The heat method at t = h^2: smooth and close to the exact geodesic distance (first-order error;
  /// on a jittered plane 1.9% mean relative error against edge paths' 6.3%, tests/core/geometry/
  /// heat_geodesic_test.cpp). Edge and face points spread their heat over their corners.
  heat,
  /// Shortest edge paths from the vertex nearest each point (an edge point's nearer end, a face point's
  /// largest coordinate): exact on the edge graph, overestimating across triangles (metrication).
  edges,
};

/// "heat" or "edges".
const char* distance_method_name(DistanceMethod m);

/// The distance (mm) of every vertex of g's mesh from `sources` (each checked as a point of a surface
/// curve on the mesh), #V; +infinity where the mesh does not connect to a source. Throws InvalidInput
/// for no sources or a point off the mesh, and what HeatGeodesic throws (degenerate triangles).
Eigen::VectorXd surface_distance(const MeshGraph& g, const std::vector<SurfacePoint>& sources, DistanceMethod method = DistanceMethod::heat);

}  // namespace unfurl
