#include "core/curves/curve_meshes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl::test {

TriMesh icosphere(int levels, double R) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> V = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> F = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& v : V) v.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    const auto m = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      V.push_back((V[static_cast<size_t>(a)] + V[static_cast<size_t>(b)]).normalized());
      return mid[key] = static_cast<int>(V.size()) - 1;
    };
    std::vector<Eigen::Vector3i> G;
    for (const auto& f : F) {
      const int a = m(f(0), f(1)), b = m(f(1), f(2)), c = m(f(2), f(0));
      G.push_back({f(0), a, c});
      G.push_back({f(1), b, a});
      G.push_back({f(2), c, b});
      G.push_back({a, b, c});
    }
    F = std::move(G);
  }
  TriMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (size_t i = 0; i < V.size(); ++i) mesh.V.row(static_cast<Eigen::Index>(i)) = R * V[i].transpose();
  mesh.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t i = 0; i < F.size(); ++i) mesh.F.row(static_cast<Eigen::Index>(i)) = F[i].transpose();
  return mesh;
}

TriMesh uv_sphere(int rings, int sectors, double R) {
  TriMesh mesh;
  const int nv = 2 + (rings - 1) * sectors;
  mesh.V.resize(nv, 3);
  mesh.V.row(0) << 0, 0, R;
  mesh.V.row(nv - 1) << 0, 0, -R;
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / sectors;
      mesh.V.row(1 + (i - 1) * sectors + j) << R * std::sin(th) * std::cos(ph), R * std::sin(th) * std::sin(ph), R * std::cos(th);
    }
  std::vector<Eigen::Vector3i> F;
  const auto id = [&](int i, int j) { return 1 + (i - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) F.push_back({0, id(1, j), id(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for (int j = 0; j < sectors; ++j) F.push_back({nv - 1, id(rings - 1, j + 1), id(rings - 1, j)});
  mesh.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t i = 0; i < F.size(); ++i) mesh.F.row(static_cast<Eigen::Index>(i)) = F[i].transpose();
  return mesh;
}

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
