#include "core/flatten/mesh/shortest_edge_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/curves/curve_meshes.h"

namespace unfurl {
namespace {

double path_length(const MeshGraph& g, const std::vector<int>& p) {
  double L = 0;
  for (size_t k = 0; k + 1 < p.size(); ++k) {
    const int e = g.entry(p[k], p[k + 1]);
    EXPECT_GE(e, 0) << "vertices " << p[k] << " and " << p[k + 1] << " are not joined by an edge";
    if (e >= 0) L += g.len[static_cast<size_t>(e)];
  }
  return L;
}

// A* with the straight-line estimate finds paths exactly as short as Dijkstra's distances, through
// one search object reused for every pair, on a noisy sphere (an irregular, curved mesh).
TEST(EdgePathSearch, PathsAreAsShortAsDijkstrasDistancesAndVisitFewerVertices) {
  const TriMesh m = test::noisy(test::icosphere(4, 10.0), 0.2, 0.3, 7);
  const MeshGraph g = mesh_graph(m);
  const int nv = m.num_vertices();
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, nv - 1);
  EdgePathSearch search(g);
  long settled = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int a = pick(rng), b = trial % 10 == 0 ? a : pick(rng);
    const std::vector<double> d = edge_distances(g, {a});
    const std::vector<int> p = search.path(a, b);
    ASSERT_FALSE(p.empty());
    EXPECT_EQ(p.front(), a);
    EXPECT_EQ(p.back(), b);
    EXPECT_NEAR(path_length(g, p), d[static_cast<size_t>(b)], 1e-12 * (1 + d[static_cast<size_t>(b)]));
    EXPECT_EQ(shortest_edge_path(g, a, b), p);  // a fresh search agrees with the reused one
    settled += search.settled();
  }
  // The searches stop at their targets and follow the estimate: on average they settle well under
  // half of the vertices a full Dijkstra settles (all of them).
  EXPECT_LT(static_cast<double>(settled) / 40, 0.5 * nv);
}

// With some edges forbidden the paths are those of Dijkstra over the allowed edges, and a target
// cut off from the source gives an empty path.
TEST(EdgePathSearch, RespectsAllowedEdgesAndReportsUnreachableTargets) {
  const TriMesh m = test::jittered_plane(16, 16.0, 0.3, 3);
  const MeshGraph g = mesh_graph(m);
  // Forbid every edge crossing the line x = 8.5 except those with both ends at y < 3: a wall with a gap.
  std::vector<unsigned char> allowed(g.nbr.size(), 1);
  const int nv = m.num_vertices();
  for (int u = 0; u < nv; ++u)
    for (int e = g.start[static_cast<size_t>(u)]; e < g.start[static_cast<size_t>(u) + 1]; ++e) {
      const int w = g.nbr[static_cast<size_t>(e)];
      const bool crosses = (m.V(u, 0) - 8.5) * (m.V(w, 0) - 8.5) < 0;
      if (crosses && !(m.V(u, 1) < 3 && m.V(w, 1) < 3)) allowed[static_cast<size_t>(e)] = 0;
    }
  EdgePathSearch search(g);
  int a = 0, b = 0;
  for (int v = 0; v < nv; ++v) {  // a near (2, 14), b near (14, 14): the gap forces a detour
    if ((m.V.row(v) - Eigen::RowVector3d(2, 14, 0)).norm() < (m.V.row(a) - Eigen::RowVector3d(2, 14, 0)).norm()) a = v;
    if ((m.V.row(v) - Eigen::RowVector3d(14, 14, 0)).norm() < (m.V.row(b) - Eigen::RowVector3d(14, 14, 0)).norm()) b = v;
  }
  const std::vector<double> d = edge_distances(g, {a}, allowed);
  const std::vector<int> p = search.path(a, b, allowed);
  ASSERT_FALSE(p.empty());
  EXPECT_NEAR(path_length(g, p), d[static_cast<size_t>(b)], 1e-12 * d[static_cast<size_t>(b)]);
  EXPECT_GT(d[static_cast<size_t>(b)], 24);  // down to the gap at y < 3 and back up (12 straight)
  for (size_t k = 0; k + 1 < p.size(); ++k) EXPECT_TRUE(allowed[static_cast<size_t>(g.entry(p[k], p[k + 1]))]);
  // Closing the gap cuts b off; the search after it still answers the open case exactly.
  std::vector<unsigned char> closed = allowed;
  for (int u = 0; u < nv; ++u)
    for (int e = g.start[static_cast<size_t>(u)]; e < g.start[static_cast<size_t>(u) + 1]; ++e)
      if ((m.V(u, 0) - 8.5) * (m.V(g.nbr[static_cast<size_t>(e)], 0) - 8.5) < 0) closed[static_cast<size_t>(e)] = 0;
  EXPECT_TRUE(search.path(a, b, closed).empty());
  EXPECT_TRUE(std::isinf(edge_distances(g, {a}, closed)[static_cast<size_t>(b)]));
  EXPECT_EQ(search.path(a, b, allowed), p);
}

}  // namespace
}  // namespace unfurl
