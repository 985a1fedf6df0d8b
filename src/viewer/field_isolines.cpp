#include "field_isolines.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/analysis/field_range.h"
#include "core/error.h"
#include "core/flatten/mesh/shortest_edge_path.h"
#include "core/geometry/isolines.h"

namespace unfurl::viewer {

FieldIsolines field_isolines(const TriMesh& mesh, const Eigen::VectorXd& phi, const std::vector<double>& levels) {
  const IsolineDomain d = isoline_domain(mesh, phi, levels);
  FieldIsolines out;
  out.levels = levels;
  std::sort(out.levels.begin(), out.levels.end());
  if (d.mesh.num_faces() == 0) return out;
  for (size_t l = 0; l < out.levels.size(); ++l) {
    const IsolineResult r = isolines(d.mesh, d.values, out.levels[l]);
    for (Eigen::Index s = 0; s < r.segments.rows(); ++s) {
      out.segments.push_back({r.points.row(r.segments(s, 0)).transpose(), r.points.row(r.segments(s, 1)).transpose()});
      out.level_of.push_back(static_cast<int>(l));
    }
  }
  return out;
}

FieldIsolines field_isolines(const TriMesh& mesh, const Eigen::VectorXd& phi, int count) {
  if (phi.size() != mesh.num_vertices()) return field_isolines(mesh, phi, std::vector<double>{});  // throws
  const FieldRange r = robust_range(phi, Eigen::VectorXd());
  return field_isolines(mesh, phi, isoline_levels(r.min, r.max, count));
}

Eigen::VectorXd curve_distance(const MeshGraph& g, const std::vector<int>& path) {
  const int nv = g.mesh->num_vertices();
  for (int v : path)
    if (v < 0 || v >= nv)
      throw InvalidInput(error_message("curve vertex " + std::to_string(v),
                                       "outside the mesh of " + std::to_string(nv) + " vertices"));
  const std::vector<double> d = edge_distances(g, path);
  return Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()));
}

FieldIsolines piece_parallels(const Chart& chart, const Eigen::VectorXd& distance, double spacing) {
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw InvalidInput(error_message("parallels", "the spacing must be positive and finite"));
  const TriMesh& m = chart.mesh;
  Eigen::VectorXd phi(m.num_vertices());
  double top = 0;
  for (Eigen::Index i = 0; i < phi.size(); ++i) {
    const int s = chart.source_vertex[static_cast<size_t>(i)];
    phi[i] = s >= 0 && s < distance.size() ? distance[s] : std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(phi[i])) top = std::max(top, phi[i]);
  }
  spacing = std::max(spacing, top / 200.0);
  std::vector<double> levels;
  for (int k = 1; (k - 0.5) * spacing < top; ++k) levels.push_back((k - 0.5) * spacing);
  return field_isolines(m, phi, levels);
}

}  // namespace unfurl::viewer
