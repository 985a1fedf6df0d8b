// Fast marching (fast_marching.h): a straight source front on a flat triangulation is carried exactly
// (every vertex gets its distance to the source's line), a point source is first-order accurate,
// masked faces are not crossed, and bad sources are refused.
#include "core/flatten/mesh/fast_marching.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"

namespace unfurl {
namespace {

// An n x m grid of unit squares in the plane z = 0 (vertex (i, j) at (i, j) scaled by h), each
// square split by the diagonal that alternates with (i + j) parity, so the triangulation is not one
// strip direction only.
TriMesh plane_grid(int n, int m, double h) {
  TriMesh mesh;
  mesh.V.resize((n + 1) * (m + 1), 3);
  const auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) mesh.V.row(id(i, j)) << h * i, h * j, 0;
  mesh.F.resize(2 * n * m, 3);
  int f = 0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2 == 0) {
        mesh.F.row(f++) << id(i, j), id(i + 1, j), id(i + 1, j + 1);
        mesh.F.row(f++) << id(i, j), id(i + 1, j + 1), id(i, j + 1);
      } else {
        mesh.F.row(f++) << id(i, j), id(i + 1, j), id(i, j + 1);
        mesh.F.row(f++) << id(i + 1, j), id(i + 1, j + 1), id(i, j + 1);
      }
    }
  return mesh;
}

TEST(FastMarching, AStraightSourceEdgeGivesEveryVertexItsDistanceToTheLineExactly) {
  const int n = 20, m = 15;
  const double h = 0.7;
  const TriMesh mesh = plane_grid(n, m, h);
  const MeshGraph g = mesh_graph(mesh);
  std::vector<int> bottom;
  for (int i = 0; i <= n; ++i) bottom.push_back(i);  // the row y = 0, consecutive vertices joined
  const Eigen::VectorXd d = fast_marching_distance(g, bottom);
  double worst = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) worst = std::max(worst, std::abs(d[v] - mesh.V(v, 1)));
  EXPECT_LT(worst, 1e-12) << "largest |d - y| over the vertices";
}

TEST(FastMarching, APointSourceIsFirstOrderAccurate) {
  // From the centre of a 40 x 40 grid, the distance at every vertex is at least the Euclidean one
  // (fast marching never undercuts a straight line in the plane) and within a few per cent of it:
  // the error of the simplest update is first order in h, and does not grow with refinement.
  for (int n : {20, 40}) {
    const double h = 10.0 / n;
    const TriMesh mesh = plane_grid(n, n, h);
    const MeshGraph g = mesh_graph(mesh);
    const int c = (n / 2) * (n + 1) + n / 2;
    const Eigen::VectorXd d = fast_marching_distance(g, {c});
    double worst_rel = 0;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      const double e = (mesh.V.row(v) - mesh.V.row(c)).norm();
      if (v == c) {
        EXPECT_EQ(d[v], 0);
        continue;
      }
      EXPECT_GE(d[v], e - 1e-12) << v;
      worst_rel = std::max(worst_rel, (d[v] - e) / e);
    }
    std::printf("point source, %d x %d grid: largest (d - |v - c|) / |v - c| = %.4f\n", n, n, worst_rel);
    EXPECT_LT(worst_rel, 0.08) << n;
  }
}

TEST(FastMarching, MaskedFacesAreNotCrossed) {
  const int n = 10, m = 10;
  const TriMesh mesh = plane_grid(n, m, 1.0);
  const MeshGraph g = mesh_graph(mesh);
  // Only the faces of the lower half (rows j < 5) are free: vertices above row 5 are not reached.
  std::vector<unsigned char> mask(static_cast<size_t>(mesh.num_faces()), 0);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    double y = 0;
    for (int k = 0; k < 3; ++k) y = std::max(y, mesh.V(mesh.F(f, k), 1));
    mask[static_cast<size_t>(f)] = y <= 5 ? 1 : 0;
  }
  std::vector<int> bottom;
  for (int i = 0; i <= n; ++i) bottom.push_back(i);
  const Eigen::VectorXd d = fast_marching_distance(g, bottom, mask);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.V(v, 1) <= 5)
      EXPECT_NEAR(d[v], mesh.V(v, 1), 1e-12) << v;
    else
      EXPECT_EQ(d[v], std::numeric_limits<double>::infinity()) << v;
  }
}

TEST(FastMarching, ASourceOutsideTheMeshOrAMaskOfAnotherSizeIsRefused) {
  const TriMesh mesh = plane_grid(3, 3, 1.0);
  const MeshGraph g = mesh_graph(mesh);
  EXPECT_THROW(fast_marching_distance(g, {mesh.num_vertices()}), InvalidInput);
  EXPECT_THROW(fast_marching_distance(g, {-1}), InvalidInput);
  EXPECT_THROW(fast_marching_distance(g, {0}, std::vector<unsigned char>(3, 1)), InvalidInput);
}

}  // namespace
}  // namespace unfurl
