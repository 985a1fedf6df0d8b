#pragma once
/// Edge-path distances over the free faces of a mesh, with buffers reused from one search to the next:
/// the sweeps of the mesh piece driver's automatic initial curve (mesh_pieces.h), which runs two per
/// piece. edge_distances (Dijkstra 1959) allocates, fills and scans #V entries per call, so a mesh
/// cut into P pieces paid O(P #V) even where every free region is small (18 925 pieces of the
/// 121k-face 2CylinderEngine.glb); a sweep here costs what it reaches, and returns exactly
/// edge_distances' distances and parents over the entries whose edge borders a free face.
#include <vector>

#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

/// Whether entry e's edge borders a face f with free_face[f] != 0 (on either side): the edges a
/// piece may grow over and its initial curve may follow.
bool entry_borders_free_face(const MeshGraph& g, const std::vector<unsigned char>& free_face, int e);

/// Dijkstra from one vertex over the entries entry_borders_free_face allows, on buffers kept between
/// sweeps (reset only where the last sweep wrote).
class FreeRegionSweep {
 public:
  explicit FreeRegionSweep(const MeshGraph& g);
  /// Sweeps from `source` over the free region's edges; returns the farthest vertex reached (largest
  /// distance, the least index among equals; `source` itself when nothing else is reached), as
  /// edge_distances followed by a scan of every vertex would. Its distances and parents stay readable
  /// until the next sweep.
  int sweep(int source, const std::vector<unsigned char>& free_face);
  /// Distance of v from the last sweep's source (+infinity when not reached).
  double distance(int v) const { return d_[static_cast<size_t>(v)]; }
  /// Predecessor of v on its shortest path in the last sweep (-1 for the source and unreached vertices).
  int parent(int v) const { return parent_[static_cast<size_t>(v)]; }
  /// The vertices the last sweep reached, in the order first reached.
  const std::vector<int>& reached() const { return touched_; }

 private:
  const MeshGraph& g_;
  std::vector<double> d_;
  std::vector<int> parent_, touched_;
};

}  // namespace unfurl
