#pragma once
/// The Dijkstra (1959) loop over a mesh graph's edges shared by edge_distances (shortest_edge_path.h)
/// and FreeRegionSweep (free_region_sweep.h): one queue and one order of relaxations, so both give the
/// same distances and parents.
#include <cmath>
#include <functional>
#include <queue>
#include <span>
#include <utility>
#include <vector>

#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl::detail {

/// Settles the vertices reachable from `sources` over the entries e with allowed(e), writing each
/// one's distance into d and (when parent is not null) its predecessor into *parent. d and *parent
/// hold #V entries, +infinity and -1 where nothing is known yet; reached(w) is called when w first
/// gets a finite distance (not for the sources).
template <class Allowed, class Reached>
void edge_dijkstra(const MeshGraph& g, std::span<const int> sources, std::vector<double>& d, std::vector<int>* parent,
                   Allowed&& allowed, Reached&& reached) {
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  for (int s : sources) {
    d[static_cast<size_t>(s)] = 0;
    q.push({0.0, s});
  }
  while (!q.empty()) {
    const auto [du, u] = q.top();
    q.pop();
    if (du > d[static_cast<size_t>(u)]) continue;
    for (int e = g.start[static_cast<size_t>(u)]; e < g.start[static_cast<size_t>(u) + 1]; ++e) {
      if (!allowed(e)) continue;
      const int w = g.nbr[static_cast<size_t>(e)];
      const double dw = du + g.len[static_cast<size_t>(e)];
      if (dw < d[static_cast<size_t>(w)]) {
        if (d[static_cast<size_t>(w)] == INFINITY) reached(w);
        d[static_cast<size_t>(w)] = dw;
        if (parent) (*parent)[static_cast<size_t>(w)] = u;
        q.push({dw, w});
      }
    }
  }
}

}  // namespace unfurl::detail
