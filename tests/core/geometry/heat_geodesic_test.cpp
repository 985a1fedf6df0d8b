#include "core/geometry/heat_geodesic.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/curves/curve_meshes.h"
#include "core/error.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/flatten/mesh/shortest_edge_path.h"
#include "core/geometry/mesh_divergence.h"
#include "core/geometry/mesh_gradient.h"
#include "core/geometry/laplace_beltrami.h"

namespace unfurl {
namespace {

// The vertex nearest to x.
int nearest_vertex(const TriMesh& m, const Eigen::Vector3d& x) {
  int best = 0;
  for (int v = 1; v < m.num_vertices(); ++v)
    if ((m.V.row(v).transpose() - x).squaredNorm() < (m.V.row(best).transpose() - x).squaredNorm()) best = v;
  return best;
}

struct Errors {
  double mean = 0, max = 0;  // relative to the exact distance
};

// Relative errors of d against the exact distances at vertices whose exact distance is in [lo, hi].
template <class Exact>
Errors relative_errors(const TriMesh& m, const Eigen::VectorXd& d, Exact exact, double lo, double hi) {
  Errors e;
  int n = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    const double x = exact(v);
    if (x < lo || x > hi) continue;
    const double r = std::abs(d[v] - x) / x;
    e.mean += r;
    e.max = std::max(e.max, r);
    ++n;
  }
  e.mean /= n;
  return e;
}

// The spread of |grad d| over the triangles (an exact distance has |grad| = 1 everywhere) whose
// corners are all at exact distance in [lo, hi]: the root mean square of |grad d| - 1.
template <class Exact>
double gradient_spread(const TriMesh& m, const Eigen::VectorXd& d, Exact exact, double lo, double hi) {
  const MatrixX3d G = face_gradients(m, d);
  double s = 0;
  int n = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    bool in = true;
    for (int k = 0; k < 3; ++k) in = in && exact(m.F(f, k)) >= lo && exact(m.F(f, k)) <= hi;
    if (!in) continue;
    s += std::pow(G.row(f).norm() - 1, 2);
    ++n;
  }
  return std::sqrt(s / n);
}

TEST(MeshDivergence, IsTheAdjointOfTheGradientAndGivesHalfTheCotangentLaplacian) {
  const TriMesh m = test::icosphere(2, 3);
  Eigen::VectorXd phi(m.num_vertices()), psi(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) {
    phi[v] = std::sin(m.V(v, 0)) + m.V(v, 1) * m.V(v, 2);
    psi[v] = std::exp(0.3 * m.V(v, 0)) + m.V(v, 1);
  }
  const Eigen::VectorXd div = vertex_divergence(m, face_gradients(m, phi));
  const Eigen::VectorXd Lphi = 0.5 * (laplace_beltrami(m, LaplaceWeights::cotangent) * phi);
  EXPECT_LT((div - Lphi).lpNorm<Eigen::Infinity>(), 1e-10 * Lphi.lpNorm<Eigen::Infinity>());
  // sum_i psi_i (div X)_i = -sum_f A_f grad(psi)_f . X_f
  const MatrixX3d X = face_gradients(m, phi), Gpsi = face_gradients(m, psi);
  double rhs = 0, scale = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const double term = 0.5 * (b - a).cross(c - a).norm() * Gpsi.row(f).dot(X.row(f));
    rhs -= term;
    scale += std::abs(term);
  }
  ASSERT_GT(std::abs(rhs), 0.05 * scale);  // not a sum that cancels to 0 by symmetry
  EXPECT_NEAR(psi.dot(vertex_divergence(m, X)), rhs, 1e-12 * scale);
}

TEST(HeatGeodesic, OnAPlaneTheDistanceFromAPointIsEuclideanWithFirstOrderError) {
  // The same 40 mm square at spacings 1 and 0.5 mm (random diagonals), the source at its centre.
  Errors e[2];
  for (int k = 0; k < 2; ++k) {
    const int n = k == 0 ? 40 : 80;
    const TriMesh m = test::jittered_plane(n, 40.0, 0.0, 3);
    const int s = nearest_vertex(m, {20, 20, 0});
    const Eigen::Vector3d X0 = m.V.row(s);
    const HeatDistanceResult r = heat_geodesic_distance(m, {s});
    EXPECT_EQ(r.underflow_faces, 0);
    EXPECT_EQ(r.distance[s], 0);
    e[k] = relative_errors(m, r.distance, [&](int v) { return (m.V.row(v).transpose() - X0).norm(); }, 3.0, 15.0);
    std::printf("plane h %.2f: relative error mean %.4f max %.4f\n", 40.0 / n, e[k].mean, e[k].max);
  }
  // Measured: mean 0.018 / 0.016, max 0.073 / 0.049 (the largest errors next to the source and
  // towards the Neumann boundary, as Crane et al. 2013, section 3.3 note).
  EXPECT_LT(e[0].mean, 0.025);
  EXPECT_LT(e[1].mean, 0.025);
  EXPECT_LT(e[0].max, 0.09);
  EXPECT_LT(e[1].max, 0.8 * e[0].max);  // refining the mesh lowers the worst error
}

TEST(HeatGeodesic, OnASphereItFollowsTheGreatCircleDistance) {
  const double R = 10;
  const TriMesh m = test::icosphere(5, R);  // 20480 triangles
  const int s = nearest_vertex(m, {0, 0, R});
  const Eigen::Vector3d n0 = m.V.row(s).normalized();
  const HeatDistanceResult r = heat_geodesic_distance(m, {s});
  const auto exact = [&](int v) { return R * std::acos(std::clamp(n0.dot(m.V.row(v).normalized()), -1.0, 1.0)); };
  const Errors e = relative_errors(m, r.distance, exact, 2.0, 0.9 * M_PI * R);
  std::printf("sphere: relative error mean %.4f max %.4f, antipode %.4f (exact %.4f)\n", e.mean, e.max,
              r.distance.maxCoeff(), M_PI * R);
  // Measured: mean 0.0076, max 0.045 (from 1 mm: 3 rings).
  EXPECT_LT(e.mean, 0.01);
  EXPECT_LT(e.max, 0.05);
  EXPECT_NEAR(r.distance.maxCoeff(), M_PI * R, 0.01 * M_PI * R);
}

TEST(HeatGeodesic, OnAJitteredMeshItIsSmootherAndCloserThanEdgePaths) {
  const TriMesh m = test::jittered_plane(40, 40.0, 0.3, 5);
  const MeshGraph g = mesh_graph(m);
  const int s = nearest_vertex(m, {20, 20, 0});
  const Eigen::Vector3d X0 = m.V.row(s);
  const auto exact = [&](int v) { return (m.V.row(v).transpose() - X0).norm(); };
  const Eigen::VectorXd heat = heat_geodesic_distance(m, {s}).distance;
  const std::vector<double> dv = edge_distances(g, {s});
  const Eigen::VectorXd dijkstra = Eigen::Map<const Eigen::VectorXd>(dv.data(), static_cast<Eigen::Index>(dv.size()));
  const Errors eh = relative_errors(m, heat, exact, 3.0, 15.0), ed = relative_errors(m, dijkstra, exact, 3.0, 15.0);
  const double sh = gradient_spread(m, heat, exact, 3.0, 15.0), sd = gradient_spread(m, dijkstra, exact, 3.0, 15.0);
  std::printf("jittered plane: relative error mean heat %.4f dijkstra %.4f, max heat %.4f dijkstra %.4f; rms(|grad| - 1) heat %.4f dijkstra %.4f\n",
              eh.mean, ed.mean, eh.max, ed.max, sh, sd);
  // Measured: mean error 0.019 against 0.063, rms(|grad| - 1) 0.055 against 0.225.
  EXPECT_LT(eh.mean, ed.mean / 2);
  EXPECT_LT(sh, sd / 2);
}

TEST(HeatGeodesic, OneFactorServesManySourcesAndUnreachedPartsAreInfinite) {
  // Two spheres apart: a source on the first leaves the second at +infinity.
  TriMesh a = test::icosphere(3, 5), b = test::icosphere(3, 5);
  b.V.col(0).array() += 20;
  TriMesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  const HeatGeodesic solver(m);
  const HeatDistanceResult r0 = solver.distance({{0, 1.0}});
  EXPECT_TRUE(std::isinf(r0.distance[a.V.rows()]));
  EXPECT_TRUE(std::isfinite(r0.distance[1]));
  // Both parts lit: the distance on each is that part's own.
  const HeatDistanceResult r1 = solver.distance({{0, 1.0}, {static_cast<int>(a.V.rows()), 1.0}});
  for (int v = 0; v < a.V.rows(); ++v) {
    EXPECT_NEAR(r1.distance[v], r0.distance[v], 1e-9);
    EXPECT_NEAR(r1.distance[v + a.V.rows()], r0.distance[v], 1e-6);
  }
  EXPECT_THROW(solver.distance({}), InvalidInput);
  EXPECT_THROW(solver.distance({{-1, 1.0}}), InvalidInput);
  EXPECT_THROW(solver.distance({{0, 0.0}}), InvalidInput);
  EXPECT_THROW(HeatGeodesic(m, {.time_factor = 0}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
