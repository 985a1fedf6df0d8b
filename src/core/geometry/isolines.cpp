#include "core/geometry/isolines.h"

#include <array>
#include <cmath>

#include "core/error.h"
#include "core/geometry/mesh_checks.h"
#include "core/mesh/topology.h"

namespace unfurl {

IsolineResult isolines(const TriMesh& mesh, const Eigen::VectorXd& phi, double level) {
  geometry_detail::check_triangle_mesh(mesh, "isolines");
  geometry_detail::check_vertex_field(mesh, phi, "isolines");
  if (!std::isfinite(level)) throw InvalidInput(error_message("isolines", "level is not finite"));
  const EdgeTopology topo = edge_topology(mesh);
  const int ne = topo.num_edges();
  auto positive = [&](int v) { return phi[v] >= level; };

  // One point per crossed edge.
  std::vector<int> edge_point(static_cast<size_t>(ne), -1);
  std::vector<Eigen::RowVector3d> pts;
  std::vector<int> pedge;
  for (int e = 0; e < ne; ++e) {
    const int a = topo.E(e, 0), b = topo.E(e, 1);
    if (positive(a) == positive(b)) continue;
    const double fa = phi[a] - level, fb = phi[b] - level;
    const double t = fa / (fa - fb);
    edge_point[static_cast<size_t>(e)] = static_cast<int>(pts.size());
    pts.push_back(mesh.V.row(a) + t * (mesh.V.row(b) - mesh.V.row(a)));
    pedge.push_back(e);
  }
  IsolineResult r;
  r.points.resize(static_cast<Eigen::Index>(pts.size()), 3);
  r.point_edge.resize(static_cast<Eigen::Index>(pts.size()));
  for (size_t k = 0; k < pts.size(); ++k) {
    r.points.row(static_cast<Eigen::Index>(k)) = pts[k];
    r.point_edge[static_cast<Eigen::Index>(k)] = pedge[k];
  }

  // One segment per triangle with two crossed sides (sign changes come in pairs).
  std::vector<std::array<int, 2>> segs;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    int found[2], count = 0;
    for (int k = 0; k < 3; ++k) {
      const int e = topo.FE(f, k);
      if (e >= 0 && edge_point[static_cast<size_t>(e)] >= 0 && count < 2)
        found[count++] = edge_point[static_cast<size_t>(e)];
    }
    if (count == 2) segs.push_back({found[0], found[1]});
  }
  r.segments.resize(static_cast<Eigen::Index>(segs.size()), 2);
  for (size_t s = 0; s < segs.size(); ++s) r.segments.row(static_cast<Eigen::Index>(s)) << segs[s][0], segs[s][1];

  // Chain: point -> incident segments (CSR); walk from ends (points with one segment) first, then loops.
  const int np = r.points.rows();
  std::vector<int> start(static_cast<size_t>(np) + 1, 0), inc(2 * segs.size());
  for (const auto& s : segs) {
    ++start[static_cast<size_t>(s[0]) + 1];
    ++start[static_cast<size_t>(s[1]) + 1];
  }
  for (int p = 0; p < np; ++p) start[static_cast<size_t>(p) + 1] += start[static_cast<size_t>(p)];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (size_t s = 0; s < segs.size(); ++s)
    for (int c = 0; c < 2; ++c) inc[static_cast<size_t>(fill[static_cast<size_t>(segs[s][c])]++)] = static_cast<int>(s);
  std::vector<bool> used(segs.size(), false);
  auto walk = [&](int p0) {
    Polyline line;
    line.points.push_back(p0);
    int p = p0;
    for (;;) {
      int next_seg = -1;
      for (int k = start[static_cast<size_t>(p)]; k < start[static_cast<size_t>(p) + 1]; ++k)
        if (!used[static_cast<size_t>(inc[static_cast<size_t>(k)])]) {
          next_seg = inc[static_cast<size_t>(k)];
          break;
        }
      if (next_seg < 0) break;
      used[static_cast<size_t>(next_seg)] = true;
      const auto& s = segs[static_cast<size_t>(next_seg)];
      p = s[0] == p ? s[1] : s[0];
      if (p == p0) {
        line.closed = true;
        break;
      }
      line.points.push_back(p);
    }
    r.polylines.push_back(std::move(line));
  };
  for (int p = 0; p < np; ++p)
    if (start[static_cast<size_t>(p) + 1] - start[static_cast<size_t>(p)] == 1 &&
        !used[static_cast<size_t>(inc[static_cast<size_t>(start[static_cast<size_t>(p)])])])
      walk(p);
  for (size_t s = 0; s < segs.size(); ++s)
    if (!used[s]) walk(segs[s][0]);
  return r;
}

}  // namespace unfurl
