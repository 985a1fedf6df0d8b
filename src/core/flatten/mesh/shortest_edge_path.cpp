#include "core/flatten/mesh/shortest_edge_path.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace unfurl {

std::vector<double> edge_distances(const MeshGraph& g, const std::vector<int>& sources,
                                   const std::vector<unsigned char>& allowed, std::vector<int>* parent) {
  const size_t nv = g.start.size() - 1;
  std::vector<double> d(nv, INFINITY);
  if (parent) parent->assign(nv, -1);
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
      if (!allowed.empty() && !allowed[static_cast<size_t>(e)]) continue;
      const int w = g.nbr[static_cast<size_t>(e)];
      const double dw = du + g.len[static_cast<size_t>(e)];
      if (dw < d[static_cast<size_t>(w)]) {
        d[static_cast<size_t>(w)] = dw;
        if (parent) (*parent)[static_cast<size_t>(w)] = u;
        q.push({dw, w});
      }
    }
  }
  return d;
}

std::vector<int> shortest_edge_path(const MeshGraph& g, int a, int b, const std::vector<unsigned char>& allowed) {
  std::vector<int> parent;
  const std::vector<double> d = edge_distances(g, {a}, allowed, &parent);
  if (!std::isfinite(d[static_cast<size_t>(b)])) return {};
  std::vector<int> path;
  for (int v = b; v != -1; v = parent[static_cast<size_t>(v)]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace unfurl
