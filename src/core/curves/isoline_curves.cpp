#include "core/curves/isoline_curves.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/geometry/isolines.h"
#include "core/mesh/topology.h"

namespace unfurl {

std::vector<double> isoline_levels(double lo, double hi, int n) {
  std::vector<double> out;
  if (n < 1 || !std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) return out;
  for (int k = 0; k < n; ++k) out.push_back(lo + (k + 0.5) * (hi - lo) / n);
  return out;
}

IsolineDomain isoline_domain(const TriMesh& mesh, const Eigen::VectorXd& phi, const std::vector<double>& levels) {
  if (phi.size() != mesh.num_vertices())
    throw InvalidInput(error_message("isolines", "the field has " + std::to_string(phi.size()) + " values for " +
                                                     std::to_string(mesh.num_vertices()) + " vertices"));
  for (double l : levels)
    if (!std::isfinite(l)) throw InvalidInput(error_message("isolines", "a level is not finite"));
  IsolineDomain d;
  d.mesh.V = mesh.V;
  std::vector<int> keep;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    bool finite = true;
    for (int j = 0; j < 3; ++j) finite = finite && std::isfinite(phi[mesh.F(f, j)]);
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (finite && (b - a).cross(c - a).norm() > 1e-12 * longest) keep.push_back(f);
  }
  d.mesh.F.resize(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t k = 0; k < keep.size(); ++k) d.mesh.F.row(static_cast<Eigen::Index>(k)) = mesh.F.row(keep[k]);
  d.values = phi.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
  return d;
}

SurfaceCurveSet isoline_curves(const TriMesh& mesh, const Eigen::VectorXd& phi, const std::vector<double>& levels,
                               const std::string& name) {
  const IsolineDomain d = isoline_domain(mesh, phi, levels);
  SurfaceCurveSet out;
  out.vertex_count = mesh.num_vertices();
  if (d.mesh.num_faces() == 0) return out;
  const TriMesh& sub = d.mesh;
  const Eigen::VectorXd& values = d.values;
  const EdgeTopology topo = edge_topology(sub);
  for (double level : levels) {
    const IsolineResult r = isolines(sub, values, level);
    char label[64];
    std::snprintf(label, sizeof label, "%s=%.6g", name.c_str(), level);
    for (const Polyline& pl : r.polylines) {
      if (pl.points.size() < (pl.closed ? 3u : 2u)) continue;
      SurfaceCurve c;
      c.name = label;
      c.closed = pl.closed;
      for (int p : pl.points) {
        const int e = r.point_edge[p];
        const int a = topo.E(e, 0), b = topo.E(e, 1);
        const double pa = values[a] - level, pb = values[b] - level;
        c.points.push_back(SurfacePoint::on_edge(a, b, std::clamp(pa / (pa - pb), 0.0, 1.0)));
      }
      out.curves.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace unfurl
