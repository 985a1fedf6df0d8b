#include "core/flatten/mesh/mesh_graph.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/geometry/vertex_normals.h"

namespace unfurl {

int MeshGraph::entry(int u, int w) const {
  const int b = start[static_cast<size_t>(u)], e = start[static_cast<size_t>(u) + 1];
  if (e - b <= 16) {  // a short list (most vertices): scanned in order
    for (int k = b; k < e; ++k) {
      const int x = nbr[static_cast<size_t>(k)];
      if (x >= w) return x == w ? k : -1;
    }
    return -1;
  }
  const auto it = std::lower_bound(nbr.begin() + b, nbr.begin() + e, w);
  return it != nbr.begin() + e && *it == w ? static_cast<int>(it - nbr.begin()) : -1;
}

MeshGraph mesh_graph(const TriMesh& mesh) {
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  if (!mesh.V.allFinite()) throw InvalidInput(error_message("mesh", "non-finite vertex coordinates"));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv)
        throw InvalidInput(error_message("face " + std::to_string(f), "vertex index outside the mesh"));
  MeshGraph g;
  g.mesh = &mesh;
  // Directed sides (u, w, face), both directions of every edge listed under u.
  std::vector<std::vector<std::pair<int, int>>> lists(static_cast<size_t>(nv));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      if (a == b) continue;
      lists[static_cast<size_t>(a)].push_back({b, f});
      lists[static_cast<size_t>(b)].push_back({a, -1 - f});  // the reverse side, face unknown yet
    }
  g.start.assign(static_cast<size_t>(nv) + 1, 0);
  for (int v = 0; v < nv; ++v) {
    auto& l = lists[static_cast<size_t>(v)];
    // Sort by neighbour, real faces (>= 0) before reverse markers, so the first of a run is a face.
    std::sort(l.begin(), l.end(), [](const auto& x, const auto& y) {
      if (x.first != y.first) return x.first < y.first;
      return x.second > y.second;
    });
    for (size_t k = 0; k < l.size(); ++k) {
      if (k > 0 && l[k].first == l[k - 1].first) continue;
      g.nbr.push_back(l[k].first);
      g.face_of.push_back(l[k].second >= 0 ? l[k].second : -1);
      g.len.push_back((mesh.V.row(v) - mesh.V.row(l[k].first)).norm());
    }
    g.start[static_cast<size_t>(v) + 1] = static_cast<int>(g.nbr.size());
  }
  g.twin.resize(g.nbr.size());
  for (int v = 0; v < nv; ++v)
    for (int e = g.start[static_cast<size_t>(v)]; e < g.start[static_cast<size_t>(v) + 1]; ++e)
      g.twin[static_cast<size_t>(e)] = g.entry(g.nbr[static_cast<size_t>(e)], v);
  double sum = 0;
  for (double l : g.len) sum += l;
  g.mean_edge = g.len.empty() ? 1.0 : sum / static_cast<double>(g.len.size());
  g.across.resize(nf, 3);
  g.area.resize(static_cast<size_t>(nf));
  bool degenerate = false;
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) g.across(f, k) = g.face(mesh.F(f, (k + 1) % 3), mesh.F(f, k));
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    g.area[static_cast<size_t>(f)] = 0.5 * (b - a).cross(c - a).norm();
    if (!(g.area[static_cast<size_t>(f)] > 0)) degenerate = true;
  }
  VertexNormalsOptions no;
  no.weighting = degenerate ? NormalWeighting::area : NormalWeighting::max;
  no.fallback = Eigen::Vector3d(0, 0, 1);
  g.N = vertex_normals(mesh, no);
  return g;
}

}  // namespace unfurl
