#include "core/curves/curve_meshes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "core/flatten/mesh/mesh_graph.h"
#include "core/mesh/sphere_mesh.h"

namespace unfurl::test {

TriMesh icosphere(int levels, double R) { return icosphere_mesh(levels, R); }

TriMesh uv_sphere(int rings, int sectors, double R) { return uv_sphere_mesh(rings, sectors, R); }

TriMesh jittered_plane(int n, double size, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  TriMesh mesh;
  mesh.V.resize((n + 1) * (n + 1), 3);
  const double h = size / n;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const bool inner = i > 0 && i < n && j > 0 && j < n;
      mesh.V.row(i * (n + 1) + j) << (j + (inner ? jitter * u(rng) : 0)) * h, (i + (inner ? jitter * u(rng) : 0)) * h, 0;
    }
  mesh.F.resize(2 * n * n, 3);
  int f = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 2, d = a + n + 1;
      if (rng() % 2) {
        mesh.F.row(f++) << a, b, c;
        mesh.F.row(f++) << a, c, d;
      } else {
        mesh.F.row(f++) << a, b, d;
        mesh.F.row(f++) << b, c, d;
      }
    }
  return mesh;
}

TriMesh noisy(const TriMesh& mesh, double normal, double tangent, unsigned seed) {
  const MeshGraph g = mesh_graph(mesh);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  TriMesh out = mesh;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector3d n = g.N.row(v);
    Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    const double a = u(rng), b = u(rng), c = u(rng);
    out.V.row(v) += (g.mean_edge * (normal * a * n + tangent * (b * t1 + c * t2) / std::sqrt(2.0))).transpose();
  }
  return out;
}

MatrixX3d curve_points(const TriMesh& mesh, const SurfaceCurve& c) { return positions(mesh, c); }

double distance_to_polyline(const Eigen::Vector3d& x, const MatrixX3d& P, bool closed) {
  double best = INFINITY;
  const int n = static_cast<int>(P.rows());
  for (int i = 0; i < n; ++i) {
    if (i + 1 == n && !closed) break;
    const Eigen::Vector3d a = P.row(i), b = P.row((i + 1) % n), ab = b - a;
    const double s = ab.squaredNorm() > 0 ? std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + s * ab - x).norm());
  }
  if (n == 1) best = (P.row(0).transpose() - x).norm();
  return best;
}

namespace {

MatrixX3d sampled(const MatrixX3d& P, bool closed, double step) {
  std::vector<Eigen::Vector3d> out;
  const int n = static_cast<int>(P.rows());
  for (int i = 0; i < n; ++i) {
    if (i + 1 == n && !closed) {
      out.push_back(P.row(i));
      break;
    }
    const Eigen::Vector3d a = P.row(i), b = P.row((i + 1) % n);
    const int k = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int j = 0; j < k; ++j) out.push_back(a + (b - a) * j / k);
  }
  MatrixX3d S(static_cast<Eigen::Index>(out.size()), 3);
  for (size_t i = 0; i < out.size(); ++i) S.row(static_cast<Eigen::Index>(i)) = out[i].transpose();
  return S;
}

}  // namespace

double hausdorff(const MatrixX3d& P, bool p_closed, const MatrixX3d& Q, bool q_closed, double step) {
  const MatrixX3d SP = sampled(P, p_closed, step), SQ = sampled(Q, q_closed, step);
  double h = 0;
  for (int i = 0; i < SP.rows(); ++i) h = std::max(h, distance_to_polyline(SP.row(i), Q, q_closed));
  for (int i = 0; i < SQ.rows(); ++i) h = std::max(h, distance_to_polyline(SQ.row(i), P, p_closed));
  return h;
}

}  // namespace unfurl::test
