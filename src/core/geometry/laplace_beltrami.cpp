#include "core/geometry/laplace_beltrami.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/error.h"
#include "core/geometry/mesh_checks.h"
#include "core/mesh/topology.h"

namespace unfurl {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Adds the off-diagonal triplets and then the diagonal -sum_j w_ij.
Eigen::SparseMatrix<double> assemble(int n, Triplets& t) {
  Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(n);
  for (const auto& e : t) row_sum[e.row()] += e.value();
  t.reserve(t.size() + static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, -row_sum[i]);
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

Eigen::SparseMatrix<double> graph_laplacian(const TriMesh& mesh, bool uniform) {
  const EdgeTopology topo = edge_topology(mesh);
  const int n = mesh.num_vertices();
  std::vector<int> degree(static_cast<size_t>(n), 0);
  for (int e = 0; e < topo.num_edges(); ++e) {
    ++degree[static_cast<size_t>(topo.E(e, 0))];
    ++degree[static_cast<size_t>(topo.E(e, 1))];
  }
  Triplets t;
  t.reserve(2 * static_cast<size_t>(topo.num_edges()));
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int a = topo.E(e, 0), b = topo.E(e, 1);
    t.emplace_back(a, b, uniform ? 1.0 / degree[static_cast<size_t>(a)] : 1.0);
    t.emplace_back(b, a, uniform ? 1.0 / degree[static_cast<size_t>(b)] : 1.0);
  }
  return assemble(n, t);
}

Eigen::SparseMatrix<double> corner_laplacian(const TriMesh& mesh, bool mean_value) {
  Triplets t;
  t.reserve(6 * static_cast<size_t>(mesh.num_faces()));
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh.V.row(mesh.F(f, k));
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F(f, k), j = mesh.F(f, (k + 1) % 3), l = mesh.F(f, (k + 2) % 3);
      const Eigen::Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double s = a.cross(b).norm(), c = a.dot(b);
      if (mean_value) {
        // tan(theta/2) at p_i, adjacent to edges i-j and i-l.
        const double la = a.norm(), lb = b.norm();
        const double half_tan = s / (la * lb + c);
        t.emplace_back(i, j, half_tan / la);
        t.emplace_back(i, l, half_tan / lb);
      } else {
        // cot(theta) at p_i, opposite edge j-l.
        const double cot = c / s;
        t.emplace_back(j, l, cot);
        t.emplace_back(l, j, cot);
      }
    }
  }
  return assemble(mesh.num_vertices(), t);
}

Eigen::SparseMatrix<double> belkin_laplacian(const TriMesh& mesh, const LaplaceOptions& o) {
  if (!(o.belkin_t >= 0) || !std::isfinite(o.belkin_t))
    throw InvalidInput(error_message("laplace_beltrami", "belkin_t must be finite and >= 0"));
  if (!(o.belkin_cutoff > 0 && o.belkin_cutoff < 1))
    throw InvalidInput(error_message("laplace_beltrami", "belkin_cutoff must be in (0, 1)"));
  const int n = mesh.num_vertices();
  // Barycentric vertex areas: sum over faces at j of A_k / 3; the mean edge length for the default t.
  Eigen::VectorXd bary = Eigen::VectorXd::Zero(n);
  double edge_sum = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const double A = 0.5 * (b - a).cross(c - a).norm();
    for (int k = 0; k < 3; ++k) bary[mesh.F(f, k)] += A / 3;
    edge_sum += (b - a).norm() + (c - b).norm() + (a - c).norm();
  }
  const double mean_edge = edge_sum / (3.0 * mesh.num_faces());
  const double t_kernel = o.belkin_t > 0 ? o.belkin_t : mean_edge * mean_edge;
  const double radius = std::sqrt(4 * t_kernel * std::log(1 / o.belkin_cutoff));
  const double scale = 1 / (4 * std::numbers::pi * t_kernel * t_kernel);

  // Vertices bucketed into cubic cells of side `radius`, sorted by cell key (CSR by sorting).
  const Eigen::RowVector3d lo = mesh.V.colwise().minCoeff();
  auto cell_of = [&](int i, int axis) {
    return static_cast<std::int64_t>(std::floor((mesh.V(i, axis) - lo[axis]) / radius));
  };
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return (x << 42) ^ (y << 21) ^ z;  // cells are non-negative and < 2^21 for any sane mesh
  };
  const Eigen::RowVector3d extent = mesh.V.colwise().maxCoeff() - lo;
  if (extent.maxCoeff() / radius >= double(1 << 20))
    throw InvalidInput(error_message("laplace_beltrami", "belkin_t is too small for the mesh's extent"));
  std::vector<std::pair<std::int64_t, int>> cells(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) cells[static_cast<size_t>(i)] = {key(cell_of(i, 0), cell_of(i, 1), cell_of(i, 2)), i};
  std::sort(cells.begin(), cells.end());
  Triplets t;
  const double r2 = radius * radius;
  for (int i = 0; i < n; ++i) {
    const std::int64_t cx = cell_of(i, 0), cy = cell_of(i, 1), cz = cell_of(i, 2);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          if (cx + dx < 0 || cy + dy < 0 || cz + dz < 0) continue;
          const std::int64_t k = key(cx + dx, cy + dy, cz + dz);
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(k, -1));
          for (; it != cells.end() && it->first == k; ++it) {
            const int j = it->second;
            if (j == i) continue;
            const double d2 = (mesh.V.row(i) - mesh.V.row(j)).squaredNorm();
            if (d2 > r2) continue;
            t.emplace_back(i, j, scale * bary[j] * std::exp(-d2 / (4 * t_kernel)));
          }
        }
  }
  return assemble(n, t);
}

}  // namespace

Eigen::SparseMatrix<double> laplace_beltrami(const TriMesh& mesh, LaplaceWeights weights,
                                             const LaplaceOptions& options) {
  geometry_detail::check_triangle_mesh(mesh, "laplace_beltrami");
  switch (weights) {
    case LaplaceWeights::combinatorial:
      return graph_laplacian(mesh, false);
    case LaplaceWeights::uniform:
      return graph_laplacian(mesh, true);
    case LaplaceWeights::mean_value:
      return corner_laplacian(mesh, true);
    case LaplaceWeights::cotangent:
      return corner_laplacian(mesh, false);
    case LaplaceWeights::belkin:
      return belkin_laplacian(mesh, options);
  }
  throw InvalidInput(error_message("laplace_beltrami", "unknown weights"));
}

const char* to_string(LaplaceWeights weights) {
  switch (weights) {
    case LaplaceWeights::combinatorial:
      return "combinatorial";
    case LaplaceWeights::uniform:
      return "uniform";
    case LaplaceWeights::mean_value:
      return "mean_value";
    case LaplaceWeights::cotangent:
      return "cotangent";
    case LaplaceWeights::belkin:
      return "belkin";
  }
  return "unknown";
}

}  // namespace unfurl
