#pragma once
/// Shortest paths along the edges of a triangle mesh (Dijkstra 1959), the discrete geodesics that
/// join the picked vertices of an initial curve and that the automatic rule of the mesh piece driver
/// grows pieces around (mesh_pieces.h).
#include <vector>

#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

/// Edge-path distances from `sources` over the edges of g whose `allowed` test passes (empty: every
/// edge); `parent` (optional) gets each vertex's predecessor on its shortest path (-1 for sources and
/// unreached vertices). Unreached vertices get +infinity.
std::vector<double> edge_distances(const MeshGraph& g, const std::vector<int>& sources,
                                   const std::vector<unsigned char>& allowed_entry = {},
                                   std::vector<int>* parent = nullptr);

/// The vertices of a shortest edge path from a to b, a first and b last ({a} when a == b); empty when
/// b cannot be reached. `allowed_entry` as edge_distances.
std::vector<int> shortest_edge_path(const MeshGraph& g, int a, int b,
                                    const std::vector<unsigned char>& allowed_entry = {});

}  // namespace unfurl
