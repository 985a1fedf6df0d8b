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

namespace {

bool degenerate(const TriMesh& m, int f) {
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > 1e-12 * longest);
}

}  // namespace

FieldIsolines field_isolines(const TriMesh& mesh, const Eigen::VectorXd& phi, const std::vector<double>& levels) {
  if (phi.size() != mesh.num_vertices())
    throw InvalidInput(error_message("isolines", "the field has " + std::to_string(phi.size()) + " values for " +
                                                     std::to_string(mesh.num_vertices()) + " vertices"));
  for (double l : levels)
    if (!std::isfinite(l)) throw InvalidInput(error_message("isolines", "a level is not finite"));
  FieldIsolines out;
  out.levels = levels;
  std::sort(out.levels.begin(), out.levels.end());
  // The triangles the field is defined on, over the same vertices (the others' values replaced by 0).
  TriMesh sub;
  sub.V = mesh.V;
  std::vector<int> keep;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    bool finite = true;
    for (int j = 0; j < 3; ++j) finite = finite && std::isfinite(phi[mesh.F(f, j)]);
    if (finite && !degenerate(mesh, f)) keep.push_back(f);
  }
  if (keep.empty()) return out;
  sub.F.resize(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t k = 0; k < keep.size(); ++k) sub.F.row(static_cast<Eigen::Index>(k)) = mesh.F.row(keep[k]);
  const Eigen::VectorXd values = phi.unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
  for (size_t l = 0; l < out.levels.size(); ++l) {
    const IsolineResult r = isolines(sub, values, out.levels[l]);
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
