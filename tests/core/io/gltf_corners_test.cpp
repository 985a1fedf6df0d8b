#include "core/io/gltf_corners.h"

#include <gtest/gtest.h>

#include <vector>

#include "support/small_meshes.h"

namespace unfurl::detail {
namespace {

TEST(GltfCorners, AVertexSeenWithTwoUvRowsBecomesTwoGltfVerticesNumberedByFirstCorner) {
  // Two triangles sharing the edge 1-2; vertex 1 has UV 1 in the first and UV 4 in the second (a seam).
  MatrixX3i F(2, 3), FUV(2, 3);
  F << 0, 1, 2, 2, 1, 3;
  FUV << 0, 1, 2, 2, 4, 3;
  const GltfCorners g = gltf_corners(F, FUV, 5);
  EXPECT_EQ(g.vertex, (std::vector<int>{0, 1, 2, 1, 3}));
  EXPECT_EQ(g.uv, (std::vector<int>{0, 1, 2, 4, 3}));
  EXPECT_EQ(g.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 3, 4}));
}

TEST(GltfCorners, EveryCornerIndexesItsOwnVertexAndUvRowAndNoPairRepeats) {
  const TriMesh m = test::icosphere(2);  // one UV row per vertex, permuted: pairs repeat at every shared vertex
  MatrixX3i FUV(m.F.rows(), 3);
  const int nv = m.num_vertices();
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) FUV(f, k) = (m.F(f, k) * 7 + (m.F(f, k) % 3 == 0 && f % 2 ? 1 : 0)) % (nv + 1);
  const GltfCorners g = gltf_corners(m.F, FUV, nv + 1);
  ASSERT_EQ(g.indices.size(), static_cast<std::size_t>(3 * m.F.rows()));
  ASSERT_EQ(g.vertex.size(), g.uv.size());
  for (Eigen::Index c = 0; c < 3 * m.F.rows(); ++c) {
    const std::uint32_t i = g.indices[static_cast<std::size_t>(c)];
    ASSERT_LT(i, g.vertex.size());
    EXPECT_EQ(g.vertex[i], m.F(c / 3, c % 3));
    EXPECT_EQ(g.uv[i], FUV(c / 3, c % 3));
  }
  for (std::size_t a = 0; a < g.vertex.size(); ++a)
    for (std::size_t b = a + 1; b < g.vertex.size(); ++b)
      EXPECT_FALSE(g.vertex[a] == g.vertex[b] && g.uv[a] == g.uv[b]) << a << " " << b;
  EXPECT_GT(g.vertex.size(), static_cast<std::size_t>(nv));  // some vertices were split
  EXPECT_EQ(g.indices[0], 0u);
}

}  // namespace
}  // namespace unfurl::detail
