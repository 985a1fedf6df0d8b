#include "support/test_curves.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/mesh/topology.h"

namespace unfurl::test {

SurfaceCurve plane_section(const TriMesh& m, const Eigen::Vector3d& n, double c) {
  const Eigen::Vector3d u = n.unitOrthogonal(), w = n.cross(u);
  std::vector<std::pair<double, SurfacePoint>> pts;
  const auto s = [&](int v) { return n.dot(m.V.row(v).transpose()) - c; };
  const auto angle = [&](const Eigen::Vector3d& p) { return std::atan2(w.dot(p), u.dot(p)); };
  for (int v = 0; v < m.num_vertices(); ++v)
    if (s(v) == 0) pts.push_back({angle(m.V.row(v).transpose()), SurfacePoint::at_vertex(v)});
  const EdgeTopology topo = edge_topology(m);
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int a = topo.E(e, 0), b = topo.E(e, 1);
    if (s(a) * s(b) >= 0) continue;
    const double t = s(a) / (s(a) - s(b));
    const SurfacePoint p = SurfacePoint::on_edge(a, b, t);
    pts.push_back({angle(position(m, p)), p});
  }
  std::sort(pts.begin(), pts.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  SurfaceCurve curve{"section", true, {}};
  for (const auto& [a, p] : pts) curve.points.push_back(p);
  return curve;
}

}  // namespace unfurl::test
