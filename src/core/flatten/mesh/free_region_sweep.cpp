#include "core/flatten/mesh/free_region_sweep.h"

#include <cmath>

#include "core/flatten/mesh/edge_dijkstra.h"

namespace unfurl {

bool entry_borders_free_face(const MeshGraph& g, const std::vector<unsigned char>& free_face, int e) {
  const int f1 = g.face_of[static_cast<size_t>(e)], t = g.twin[static_cast<size_t>(e)];
  const int f2 = t >= 0 ? g.face_of[static_cast<size_t>(t)] : -1;
  return (f1 >= 0 && free_face[static_cast<size_t>(f1)]) || (f2 >= 0 && free_face[static_cast<size_t>(f2)]);
}

FreeRegionSweep::FreeRegionSweep(const MeshGraph& g)
    : g_(g), d_(g.start.size() - 1, INFINITY), parent_(g.start.size() - 1, -1) {}

int FreeRegionSweep::sweep(int source, const std::vector<unsigned char>& free_face) {
  for (int v : touched_) {
    d_[static_cast<size_t>(v)] = INFINITY;
    parent_[static_cast<size_t>(v)] = -1;
  }
  touched_.clear();
  // The loop of edge_distances (edge_dijkstra.h): the same distances and parents.
  touched_.push_back(source);
  const int sources[] = {source};
  detail::edge_dijkstra(
      g_, sources, d_, &parent_, [&](int e) { return entry_borders_free_face(g_, free_face, e); },
      [&](int w) { touched_.push_back(w); });
  int best = source;
  for (int v : touched_) {
    const double dv = d_[static_cast<size_t>(v)], db = d_[static_cast<size_t>(best)];
    if (dv > db || (dv == db && v < best)) best = v;
  }
  return best;
}

}  // namespace unfurl
