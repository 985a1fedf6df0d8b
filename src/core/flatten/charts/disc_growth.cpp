#include "core/flatten/charts/disc_growth.h"

#include <Eigen/Geometry>
#include <cmath>
#include <queue>
#include <utility>

namespace unfurl {

ChartAdjacency chart_adjacency(const TriMesh& mesh) {
  ChartAdjacency a;
  a.topo = edge_topology(mesh);
  const int nf = mesh.num_faces();
  a.neighbour = MatrixX3i::Constant(nf, 3, -1);
  a.normal = MatrixX3d::Zero(nf, 3);
  a.centroid.resize(nf, 3);
  a.area.assign(static_cast<size_t>(nf), 0.0);
  a.joinable.assign(static_cast<size_t>(nf), 1);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d p = mesh.V.row(mesh.F(f, 0)), q = mesh.V.row(mesh.F(f, 1)), r = mesh.V.row(mesh.F(f, 2));
    const Eigen::Vector3d n = (q - p).cross(r - p);
    const double len = n.norm();
    a.area[static_cast<size_t>(f)] = 0.5 * len;
    if (len > 0 && std::isfinite(len)) a.normal.row(f) = n / len;
    a.centroid.row(f) = (p + q + r) / 3.0;
    for (int k = 0; k < 3; ++k)
      if (a.topo.FE(f, k) < 0) a.joinable[static_cast<size_t>(f)] = 0;
  }
  for (int e = 0; e < a.topo.num_edges(); ++e) {
    if (a.topo.valence(e) != 2) continue;
    const int h1 = a.topo.edge_halfedges[static_cast<size_t>(a.topo.edge_start[static_cast<size_t>(e)])];
    const int h2 = a.topo.edge_halfedges[static_cast<size_t>(a.topo.edge_start[static_cast<size_t>(e)] + 1)];
    const int f1 = h1 / 3, k1 = h1 % 3, f2 = h2 / 3, k2 = h2 % 3;
    if (f1 == f2) continue;
    const bool opposite = mesh.F(f1, k1) == mesh.F(f2, (k2 + 1) % 3) && mesh.F(f1, (k1 + 1) % 3) == mesh.F(f2, k2);
    if (!opposite) continue;
    a.neighbour(f1, k1) = f2;
    a.neighbour(f2, k2) = f1;
  }
  return a;
}

std::vector<int> grow_disc(const ChartAdjacency& adj, const TriMesh& mesh, int seed, std::vector<int>& label,
                           int free_label, int region, const DiscGrowOptions& opts, DiscGrowScratch& scratch) {
  scratch.vertex_faces.resize(static_cast<size_t>(mesh.num_vertices()), 0);
  scratch.edge_faces.resize(static_cast<size_t>(adj.topo.num_edges()), 0);
  std::vector<int>& vf = scratch.vertex_faces;
  std::vector<int>& ef = scratch.edge_faces;
  std::vector<int> taken = {seed};
  label[static_cast<size_t>(seed)] = region;
  if (!adj.joinable[static_cast<size_t>(seed)]) return taken;

  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  double area = 0;
  const Eigen::Vector3d c0 = adj.centroid.row(seed);
  const double cos_max = std::isfinite(opts.max_normal_angle) ? std::cos(opts.max_normal_angle) : -2.0;
  auto add = [&](int f) {
    for (int k = 0; k < 3; ++k) {
      ++vf[static_cast<size_t>(mesh.F(f, k))];
      ++ef[static_cast<size_t>(adj.topo.FE(f, k))];
    }
    normal_sum += adj.area[static_cast<size_t>(f)] * adj.normal.row(f).transpose();
    area += adj.area[static_cast<size_t>(f)];
  };
  // Sides of t on the region's boundary, or -1 when t cannot join (an edge already inside, or one
  // shared with a face across a seam).
  auto shared_sides = [&](int t, int& side) {
    int s = 0;
    for (int k = 0; k < 3; ++k) {
      const int n = ef[static_cast<size_t>(adj.topo.FE(t, k))];
      if (n == 0) continue;
      const int g = adj.neighbour(t, k);
      if (n >= 2 || g < 0 || label[static_cast<size_t>(g)] != region) return -1;
      ++s;
      side = k;
    }
    return s;
  };
  auto cost = [&](int t, int s) {
    const Eigen::Vector3d c = adj.centroid.row(t);
    if (opts.cost == DiscGrowOptions::Cost::Distance) return (c - c0).norm();
    const double nn = normal_sum.norm();
    const double planarity = nn > 0 ? 1.0 - adj.normal.row(t).dot(normal_sum / nn) : 0.0;
    const double radius = std::sqrt(area / M_PI);
    const double compact = radius > 0 ? (c - c0).norm() / radius : 0.0;
    return planarity + opts.compactness * compact - (s >= 2 ? 0.25 : 0.0);
  };
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  auto push_neighbours = [&](int f) {
    for (int k = 0; k < 3; ++k) {
      const int g = adj.neighbour(f, k);
      if (g < 0 || label[static_cast<size_t>(g)] != free_label || !adj.joinable[static_cast<size_t>(g)]) continue;
      int side = -1;
      const int s = shared_sides(g, side);
      if (s > 0) heap.emplace(cost(g, s), g);
    }
  };
  add(seed);
  push_neighbours(seed);
  while (!heap.empty() && area < opts.max_area && static_cast<int>(taken.size()) < opts.max_faces) {
    const auto [c, t] = heap.top();
    heap.pop();
    if (label[static_cast<size_t>(t)] != free_label) continue;
    int side = -1;
    const int s = shared_sides(t, side);
    if (s <= 0 || s == 3) continue;
    if (s == 1 && vf[static_cast<size_t>(mesh.F(t, (side + 2) % 3))] > 0) continue;  // would pinch or make a hole
    if (adj.area[static_cast<size_t>(t)] > 0 && cos_max > -2.0) {
      const double nn = normal_sum.norm();
      if (nn > 0 && adj.normal.row(t).dot(normal_sum / nn) < cos_max) continue;
    }
    const double now = cost(t, s);
    if (now > c + 1e-12 && !heap.empty() && now > heap.top().first) {  // stale key: wait for its turn
      heap.emplace(now, t);
      continue;
    }
    label[static_cast<size_t>(t)] = region;
    taken.push_back(t);
    add(t);
    push_neighbours(t);
  }
  for (int f : taken)
    for (int k = 0; k < 3; ++k) {
      vf[static_cast<size_t>(mesh.F(f, k))] = 0;
      ef[static_cast<size_t>(adj.topo.FE(f, k))] = 0;
    }
  return taken;
}

std::vector<std::vector<int>> cover_by_discs(const ChartAdjacency& adj, const TriMesh& mesh,
                                             const std::vector<int>& faces, const std::vector<int>& seeds,
                                             std::vector<int>& label, int free_label, int first_region,
                                             const std::vector<DiscGrowOptions>& opts_per_seed,
                                             const DiscGrowOptions& rest_opts, DiscGrowScratch& scratch) {
  std::vector<std::vector<int>> out;
  int r = first_region;
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (label[static_cast<size_t>(seeds[i])] != free_label) continue;
    const DiscGrowOptions& o = i < opts_per_seed.size() ? opts_per_seed[i] : rest_opts;
    out.push_back(grow_disc(adj, mesh, seeds[i], label, free_label, r++, o, scratch));
  }
  for (int f : faces)
    if (label[static_cast<size_t>(f)] == free_label)
      out.push_back(grow_disc(adj, mesh, f, label, free_label, r++, rest_opts, scratch));
  return out;
}

}  // namespace unfurl
