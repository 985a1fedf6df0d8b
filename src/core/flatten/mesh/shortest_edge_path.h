#pragma once
/// Shortest paths along the edges of a triangle mesh (Dijkstra 1959), the discrete geodesics that
/// join the picked vertices of an initial curve and that the automatic rule of the mesh piece driver
/// grows pieces around (mesh_pieces.h).
#include <utility>
#include <vector>

#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

/// Edge-path distances from `sources` over the edges of g whose `allowed` test passes (empty: every
/// edge); `parent` (optional) gets each vertex's predecessor on its shortest path (-1 for sources and
/// unreached vertices). Unreached vertices get +infinity.
std::vector<double> edge_distances(const MeshGraph& g, const std::vector<int>& sources,
                                   const std::vector<unsigned char>& allowed_entry = {},
                                   std::vector<int>* parent = nullptr);

/// One-pair shortest edge paths on one graph, searched by A* (Hart, Nilsson and Raphael 1968) with the
/// straight-line distance to the target as the estimate: admissible and consistent because every
/// edge's length is the 3D distance of its ends (triangle inequality), so the search stops with a
/// shortest path once the target is settled, having visited only the vertices whose distance plus
/// estimate is below the path's length. Its buffers are reused from one query to the next (reset
/// only where the last query wrote), so a curve of many legs pays for what each leg visits, not #V.
class EdgePathSearch {
 public:
  explicit EdgePathSearch(const MeshGraph& g);
  /// The vertices of a shortest edge path from a to b, a first and b last ({a} when a == b); empty
  /// when b cannot be reached. `allowed_entry` as edge_distances.
  std::vector<int> path(int a, int b, const std::vector<unsigned char>& allowed_entry = {});
  /// Vertices settled by the last path() call (what the estimate saved is #V minus this, at most).
  int settled() const { return settled_; }

 private:
  const MeshGraph& g_;
  std::vector<double> d_;
  std::vector<int> parent_, touched_;
  std::vector<std::pair<double, int>> heap_;
  int settled_ = 0;
};

/// The vertices of a shortest edge path from a to b, a first and b last ({a} when a == b); empty when
/// b cannot be reached. `allowed_entry` as edge_distances. One EdgePathSearch query.
std::vector<int> shortest_edge_path(const MeshGraph& g, int a, int b,
                                    const std::vector<unsigned char>& allowed_entry = {});

}  // namespace unfurl
