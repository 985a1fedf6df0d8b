#include "core/flatten/mesh/free_region_sweep.h"

#include <cmath>
#include <functional>
#include <queue>
#include <utility>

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
  // The loop of edge_distances, step for step (same queue, same order of relaxations): the same
  // distances and parents.
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  d_[static_cast<size_t>(source)] = 0;
  touched_.push_back(source);
  q.push({0.0, source});
  while (!q.empty()) {
    const auto [du, u] = q.top();
    q.pop();
    if (du > d_[static_cast<size_t>(u)]) continue;
    for (int e = g_.start[static_cast<size_t>(u)]; e < g_.start[static_cast<size_t>(u) + 1]; ++e) {
      if (!entry_borders_free_face(g_, free_face, e)) continue;
      const int w = g_.nbr[static_cast<size_t>(e)];
      const double dw = du + g_.len[static_cast<size_t>(e)];
      if (dw < d_[static_cast<size_t>(w)]) {
        if (std::isinf(d_[static_cast<size_t>(w)])) touched_.push_back(w);
        d_[static_cast<size_t>(w)] = dw;
        parent_[static_cast<size_t>(w)] = u;
        q.push({dw, w});
      }
    }
  }
  int best = source;
  for (int v : touched_) {
    const double dv = d_[static_cast<size_t>(v)], db = d_[static_cast<size_t>(best)];
    if (dv > db || (dv == db && v < best)) best = v;
  }
  return best;
}

}  // namespace unfurl
