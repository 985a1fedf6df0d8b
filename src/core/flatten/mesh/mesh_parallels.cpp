#include "core/flatten/mesh/mesh_parallels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/flatten/mesh/fast_marching.h"
#include "core/geometry/heat_geodesic.h"

namespace unfurl {

namespace {

// Whether entry e's edge borders a free face (the edges a piece may grow over).
bool allowed(const MeshGraph& g, const std::vector<unsigned char>& free_face, int e) {
  const int f1 = g.face_of[static_cast<size_t>(e)], t = g.twin[static_cast<size_t>(e)];
  const int f2 = t >= 0 ? g.face_of[static_cast<size_t>(t)] : -1;
  return (f1 >= 0 && free_face[static_cast<size_t>(f1)]) || (f2 >= 0 && free_face[static_cast<size_t>(f2)]);
}

// Breadth-first order from the curve over the allowed edges; hop[v] = edges from the curve (-1: not reached).
std::vector<int> bfs(const MeshGraph& g, const std::vector<int>& curve, const std::vector<unsigned char>& free_face,
                     std::vector<int>& hop) {
  hop.assign(static_cast<size_t>(g.mesh->num_vertices()), -1);
  std::vector<int> order;
  for (int v : curve)
    if (hop[static_cast<size_t>(v)] < 0) hop[static_cast<size_t>(v)] = 0, order.push_back(v);
  for (size_t q = 0; q < order.size(); ++q) {
    const int u = order[q];
    for (int e = g.start[static_cast<size_t>(u)]; e < g.start[static_cast<size_t>(u) + 1]; ++e) {
      const int w = g.nbr[static_cast<size_t>(e)];
      if (hop[static_cast<size_t>(w)] >= 0 || !allowed(g, free_face, e)) continue;
      hop[static_cast<size_t>(w)] = hop[static_cast<size_t>(u)] + 1;
      order.push_back(w);
    }
  }
  return order;
}

}  // namespace

MeshParallels hop_parallels(const MeshGraph& g, const std::vector<int>& curve,
                            const std::vector<unsigned char>& free_face) {
  const size_t nv = static_cast<size_t>(g.mesh->num_vertices());
  MeshParallels p;
  p.rule = ParallelsRule::Hops;
  const std::vector<int> order = bfs(g, curve, free_face, p.band);
  p.parent.assign(nv, -1);
  p.distance.assign(nv, INFINITY);
  for (int v : curve) p.distance[static_cast<size_t>(v)] = 0;
  for (int v : order) {
    const int h = p.band[static_cast<size_t>(v)];
    if (h == 0) continue;
    for (int e = g.start[static_cast<size_t>(v)]; e < g.start[static_cast<size_t>(v) + 1]; ++e) {
      const int u = g.nbr[static_cast<size_t>(e)];
      if (p.band[static_cast<size_t>(u)] != h - 1 || !allowed(g, free_face, e)) continue;
      const double du = p.distance[static_cast<size_t>(u)] + g.len[static_cast<size_t>(e)];
      if (du < p.distance[static_cast<size_t>(v)])
        p.distance[static_cast<size_t>(v)] = du, p.parent[static_cast<size_t>(v)] = u;
    }
  }
  return p;
}

MeshParallels distance_parallels(const MeshGraph& g, const std::vector<int>& curve,
                                 const std::vector<unsigned char>& free_face, const Eigen::VectorXd& d) {
  const size_t nv = static_cast<size_t>(g.mesh->num_vertices());
  if (static_cast<size_t>(d.size()) != nv)
    throw InvalidInput(error_message("parallels", "the distance needs one value per vertex"));
  MeshParallels p;
  p.rule = ParallelsRule::Heat;
  std::vector<int> hop;
  const std::vector<int> order = bfs(g, curve, free_face, hop);
  p.distance.assign(nv, INFINITY);
  for (int v : order) p.distance[static_cast<size_t>(v)] = hop[static_cast<size_t>(v)] == 0 ? 0.0 : d[v];
  // The spacing: the median distance of the curve's neighbours off the curve (one grid step on a grid).
  std::vector<double> first;
  for (int v : curve)
    for (int e = g.start[static_cast<size_t>(v)]; e < g.start[static_cast<size_t>(v) + 1]; ++e) {
      const int u = g.nbr[static_cast<size_t>(e)];
      const double du = p.distance[static_cast<size_t>(u)];
      if (hop[static_cast<size_t>(u)] == 1 && allowed(g, free_face, e) && std::isfinite(du) && du > 0)
        first.push_back(du);
    }
  if (!first.empty()) {
    std::nth_element(first.begin(), first.begin() + static_cast<std::ptrdiff_t>(first.size() / 2), first.end());
    p.spacing = first[first.size() / 2];
  }
  if (!(p.spacing > 0)) p.spacing = g.mean_edge > 0 ? g.mean_edge : 1;
  // A vertex off the curve that the heat method puts at or below the curve (smoothing near it) is
  // kept just above it, so that it still descends onto the curve.
  const double floor_d = 1e-9 * p.spacing;
  p.band.assign(nv, -1);
  for (int v : order) {
    double& dv = p.distance[static_cast<size_t>(v)];
    if (hop[static_cast<size_t>(v)] == 0) {
      p.band[static_cast<size_t>(v)] = 0;
    } else if (std::isfinite(dv)) {
      dv = std::max(dv, floor_d);
      p.band[static_cast<size_t>(v)] = static_cast<int>(std::max(1.0, std::round(dv / p.spacing)));
    }
  }
  p.parent.assign(nv, -1);
  for (int v : order) {
    const double dv = p.distance[static_cast<size_t>(v)];
    if (p.band[static_cast<size_t>(v)] <= 0) continue;
    double best = 0;
    for (int e = g.start[static_cast<size_t>(v)]; e < g.start[static_cast<size_t>(v) + 1]; ++e) {
      const int u = g.nbr[static_cast<size_t>(e)];
      const double du = p.distance[static_cast<size_t>(u)], l = g.len[static_cast<size_t>(e)];
      if (p.band[static_cast<size_t>(u)] < 0 || !(du < dv) || !(l > 0) || !allowed(g, free_face, e)) continue;
      const double slope = (dv - du) / l;
      if (slope > best) best = slope, p.parent[static_cast<size_t>(v)] = u;
    }
  }
  return p;
}

MeshParallels ParallelsMaker::operator()(const MeshGraph& g, const std::vector<int>& curve,
                                         const std::vector<unsigned char>& free_face) const {
  if (rule_ == ParallelsRule::Hops) return hop_parallels(g, curve, free_face);
  if (distance_) return distance_parallels(g, curve, free_face, distance_(g, curve));
  if (rule_ == ParallelsRule::Marching) {
    MeshParallels p = distance_parallels(g, curve, free_face, fast_marching_distance(g, curve, free_face));
    p.rule = ParallelsRule::Marching;
    return p;
  }
  if (mesh_ != g.mesh) {
    mesh_ = g.mesh;
    heat_.reset();
    heat_error_.clear();
    try {
      heat_ = std::make_shared<const HeatGeodesic>(*g.mesh);
    } catch (const InvalidInput& e) {
      heat_error_ = e.what();
    } catch (const SolverError& e) {
      heat_error_ = e.what();
    }
  }
  std::string why = heat_error_;
  if (heat_) {
    std::vector<HeatSource> sources;
    for (int v : curve) sources.push_back({v, 1.0});
    const HeatDistanceResult r = heat_->distance(sources);
    if (r.underflow_faces == 0) return distance_parallels(g, curve, free_face, r.distance);
    why = "the heat underflowed on " + std::to_string(r.underflow_faces) + " face(s) far from the curve";
  }
  MeshParallels p = hop_parallels(g, curve, free_face);
  p.notes.push_back("parallels: hop rings, the heat distance is unavailable (" + why + ")");
  return p;
}

}  // namespace unfurl
