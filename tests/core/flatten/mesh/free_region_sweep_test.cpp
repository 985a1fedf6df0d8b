#include "core/flatten/mesh/free_region_sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/curves/curve_meshes.h"
#include "core/flatten/mesh/shortest_edge_path.h"

namespace unfurl {
namespace {

// Every sweep, through one object reused for all of them, gives exactly (bit for bit) the distances
// and parents of edge_distances over the entries bordering a free face, on random free masks of a
// noisy sphere (several free regions each), and the farthest vertex a scan of all vertices finds
// (largest distance, least index); the vertices it reports reached are those with a finite distance.
TEST(FreeRegionSweep, EqualsDijkstraOverTheFreeFacesEdgesOnRandomMasks) {
  const TriMesh m = test::noisy(test::icosphere(3, 10.0), 0.2, 0.3, 5);
  const MeshGraph g = mesh_graph(m);
  const int nv = m.num_vertices(), nf = m.num_faces();
  std::mt19937 rng(13);
  FreeRegionSweep sweep(g);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<unsigned char> free_face(static_cast<size_t>(nf));
    std::bernoulli_distribution keep(0.15 + 0.028 * trial);
    for (auto& x : free_face) x = keep(rng) ? 1 : 0;
    std::vector<unsigned char> allowed(g.nbr.size());
    for (size_t e = 0; e < allowed.size(); ++e) allowed[e] = entry_borders_free_face(g, free_face, static_cast<int>(e));
    const int source = std::uniform_int_distribution<int>(0, nv - 1)(rng);
    std::vector<int> parent;
    const std::vector<double> d = edge_distances(g, {source}, allowed, &parent);
    int far = -1;
    for (int v = 0; v < nv; ++v)
      if (std::isfinite(d[static_cast<size_t>(v)]) &&
          (far < 0 || d[static_cast<size_t>(v)] > d[static_cast<size_t>(far)]))
        far = v;
    EXPECT_EQ(sweep.sweep(source, free_face), far) << "trial " << trial;
    long finite = 0;
    for (int v = 0; v < nv; ++v) {
      ASSERT_EQ(sweep.distance(v), d[static_cast<size_t>(v)]) << "trial " << trial << " vertex " << v;
      ASSERT_EQ(sweep.parent(v), parent[static_cast<size_t>(v)]) << "trial " << trial << " vertex " << v;
      finite += std::isfinite(d[static_cast<size_t>(v)]);
    }
    EXPECT_EQ(static_cast<long>(sweep.reached().size()), finite);
  }
}

// A vertex with no free face around it reaches nothing but itself: it is its own farthest vertex,
// at distance 0, with no parent; a later sweep leaves nothing of it behind.
TEST(FreeRegionSweep, SourceWithoutFreeFacesIsItsOwnFarthestVertex) {
  const TriMesh m = test::icosphere(2, 1.0);
  const MeshGraph g = mesh_graph(m);
  FreeRegionSweep sweep(g);
  const std::vector<unsigned char> all(static_cast<size_t>(m.num_faces()), 1), none(all.size(), 0);
  EXPECT_NE(sweep.sweep(0, all), 0);
  EXPECT_EQ(sweep.sweep(5, none), 5);
  EXPECT_EQ(sweep.distance(5), 0.0);
  EXPECT_EQ(sweep.parent(5), -1);
  EXPECT_EQ(sweep.reached().size(), 1u);
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (v != 5) {
      EXPECT_TRUE(std::isinf(sweep.distance(v))) << v;
    }
  }
}

}  // namespace
}  // namespace unfurl
