#include "core/flatten/mesh/shortest_edge_path.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/flatten/mesh/edge_dijkstra.h"

namespace unfurl {

std::vector<double> edge_distances(const MeshGraph& g, const std::vector<int>& sources,
                                   const std::vector<unsigned char>& allowed, std::vector<int>* parent) {
  const size_t nv = g.start.size() - 1;
  std::vector<double> d(nv, INFINITY);
  if (parent) parent->assign(nv, -1);
  detail::edge_dijkstra(
      g, sources, d, parent, [&](int e) { return allowed.empty() || allowed[static_cast<size_t>(e)]; }, [](int) {});
  return d;
}

EdgePathSearch::EdgePathSearch(const MeshGraph& g) : g_(g) {
  const size_t nv = g.start.size() - 1;
  d_.assign(nv, INFINITY);
  parent_.assign(nv, -1);
}

std::vector<int> EdgePathSearch::path(int a, int b, const std::vector<unsigned char>& allowed) {
  for (int v : touched_) d_[static_cast<size_t>(v)] = INFINITY, parent_[static_cast<size_t>(v)] = -1;
  touched_.clear();
  heap_.clear();
  settled_ = 0;
  const MatrixX3d& V = g_.mesh->V;
  const Eigen::Vector3d B = V.row(b);
  const auto estimate = [&](int v) { return (V.row(v).transpose() - B).norm(); };
  // A min-heap of (distance + estimate, vertex); stale entries are skipped when popped.
  const auto later = [](const std::pair<double, int>& x, const std::pair<double, int>& y) { return x > y; };
  d_[static_cast<size_t>(a)] = 0;
  touched_.push_back(a);
  heap_.push_back({estimate(a), a});
  bool found = a == b;
  while (!heap_.empty() && !found) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const auto [fu, u] = heap_.back();
    heap_.pop_back();
    const double du = d_[static_cast<size_t>(u)];
    if (fu > du + estimate(u)) continue;  // stale
    ++settled_;
    if (u == b) {
      found = true;
      break;
    }
    for (int e = g_.start[static_cast<size_t>(u)]; e < g_.start[static_cast<size_t>(u) + 1]; ++e) {
      if (!allowed.empty() && !allowed[static_cast<size_t>(e)]) continue;
      const int w = g_.nbr[static_cast<size_t>(e)];
      const double dw = du + g_.len[static_cast<size_t>(e)];
      double& dref = d_[static_cast<size_t>(w)];
      if (dw < dref) {
        if (!std::isfinite(dref)) touched_.push_back(w);
        dref = dw;
        parent_[static_cast<size_t>(w)] = u;
        heap_.push_back({dw + estimate(w), w});
        std::push_heap(heap_.begin(), heap_.end(), later);
      }
    }
  }
  if (!found) return {};
  std::vector<int> out;
  for (int v = b; v != -1; v = parent_[static_cast<size_t>(v)]) out.push_back(v);
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<int> shortest_edge_path(const MeshGraph& g, int a, int b, const std::vector<unsigned char>& allowed) {
  return EdgePathSearch(g).path(a, b, allowed);
}

}  // namespace unfurl
