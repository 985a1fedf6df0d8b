#include "core/geometry/heat_geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "core/error.h"
#include "core/geometry/laplace_beltrami.h"
#include "core/geometry/mesh_checks.h"
#include "core/geometry/mesh_divergence.h"
#include "core/geometry/mesh_gradient.h"
#include "core/geometry/voronoi_area.h"

namespace unfurl {

namespace {

using Sparse = Eigen::SparseMatrix<double>;

int find_root(std::vector<int>& parent, int v) {
  while (parent[static_cast<size_t>(v)] != v) {
    parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    v = parent[static_cast<size_t>(v)];
  }
  return v;
}

double mean_edge_length(const TriMesh& mesh) {
  double sum = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) sum += (mesh.V.row(mesh.F(f, k)) - mesh.V.row(mesh.F(f, (k + 1) % 3))).norm();
  return sum / (3.0 * mesh.num_faces());
}

}  // namespace

HeatGeodesic::HeatGeodesic(const TriMesh& mesh, const HeatGeodesicOptions& opts) : mesh_(&mesh) {
  geometry_detail::check_triangle_mesh(mesh, "heat_geodesic");
  if (!(opts.time_factor > 0) || !std::isfinite(opts.time_factor))
    throw InvalidInput(error_message("heat_geodesic", "time_factor must be a positive number"));
  const int n = mesh.num_vertices();
  const double h = mean_edge_length(mesh);
  t_ = opts.time_factor * h * h;
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 1; k < 3; ++k) {
      const int a = find_root(parent, mesh.F(f, 0)), b = find_root(parent, mesh.F(f, k));
      if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
    }
  component_.resize(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) component_[static_cast<size_t>(v)] = find_root(parent, v);

  const Sparse Lc = 0.5 * laplace_beltrami(mesh, LaplaceWeights::cotangent);
  const Eigen::VectorXd area = mixed_voronoi_areas(mesh).vertex;
  // A vertex in no face has no area and no Laplacian row: give it a unit diagonal so both systems stay
  // definite (its heat and distance are not used).
  Eigen::VectorXd mass = area;
  for (int v = 0; v < n; ++v)
    if (!(mass[v] > 0)) mass[v] = h * h;
  Sparse M(n, n);
  M.reserve(Eigen::VectorXi::Constant(n, 1));
  for (int v = 0; v < n; ++v) M.insert(v, v) = mass[v];
  heat_.compute(M - t_ * Lc);
  if (heat_.info() != Eigen::Success) throw SolverError(error_message("heat_geodesic", "the heat system could not be factored"));
  // -L_c is positive semi-definite with the constants of each part as its kernel; eps M removes it
  // (the right-hand side of step III sums to 0 over each part, so the shift eps adds is O(eps)).
  poisson_.compute(-Lc + (1e-10 / t_) * M);
  if (poisson_.info() != Eigen::Success)
    throw SolverError(error_message("heat_geodesic", "the Poisson system could not be factored"));
}

HeatDistanceResult HeatGeodesic::distance(const std::vector<HeatSource>& sources) const {
  const TriMesh& mesh = *mesh_;
  const int n = mesh.num_vertices();
  if (sources.empty()) throw InvalidInput(error_message("heat_geodesic", "no source"));
  std::vector<char> has_face(static_cast<size_t>(n), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) has_face[static_cast<size_t>(mesh.F(f, k))] = 1;
  Eigen::VectorXd u0 = Eigen::VectorXd::Zero(n);
  std::vector<char> lit(static_cast<size_t>(n), 0);  // per component root: holds a source
  for (const HeatSource& s : sources) {
    if (s.vertex < 0 || s.vertex >= n || !has_face[static_cast<size_t>(s.vertex)])
      throw InvalidInput(error_message("heat_geodesic", "source vertex " + std::to_string(s.vertex) +
                                                            (s.vertex < 0 || s.vertex >= n ? " is outside the mesh" : " is in no face")));
    if (!(s.weight > 0) || !std::isfinite(s.weight))
      throw InvalidInput(error_message("heat_geodesic", "source weight must be a positive number"));
    u0[s.vertex] += s.weight;
    lit[static_cast<size_t>(component_[static_cast<size_t>(s.vertex)])] = 1;
  }
  const Eigen::VectorXd u = heat_.solve(u0);
  MatrixX3d X = face_gradients(mesh, u);
  HeatDistanceResult out;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const double g = X.row(f).norm();
    if (g > 0 && std::isfinite(g)) {
      X.row(f) /= -g;
    } else {
      X.row(f).setZero();
      if (lit[static_cast<size_t>(component_[static_cast<size_t>(mesh.F(f, 0))])]) ++out.underflow_faces;
    }
  }
  // Step III: L_c phi = div X, solved as (-L_c + eps M) phi = -div X.
  out.distance = poisson_.solve(-vertex_divergence(mesh, X));
  // Shift each lit part so that its sources average 0.
  std::vector<double> sum(static_cast<size_t>(n), 0.0), weight(static_cast<size_t>(n), 0.0);
  for (const HeatSource& s : sources) {
    const size_t c = static_cast<size_t>(component_[static_cast<size_t>(s.vertex)]);
    sum[c] += s.weight * out.distance[s.vertex];
    weight[c] += s.weight;
  }
  for (int v = 0; v < n; ++v) {
    const size_t c = static_cast<size_t>(component_[static_cast<size_t>(v)]);
    out.distance[v] = lit[c] && has_face[static_cast<size_t>(v)] ? out.distance[v] - sum[c] / weight[c]
                                                                   : std::numeric_limits<double>::infinity();
  }
  return out;
}

HeatDistanceResult heat_geodesic_distance(const TriMesh& mesh, const std::vector<int>& vertices, const HeatGeodesicOptions& opts) {
  std::vector<HeatSource> s;
  for (int v : vertices) s.push_back({v, 1.0});
  return HeatGeodesic(mesh, opts).distance(s);
}

}  // namespace unfurl
