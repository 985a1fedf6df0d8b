#include "core/mesh/uv_outline.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/mesh/topology.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

TEST(UvOutline, GridDiscOutlineIsItsBoundary) {
  const TriMesh m = test::grid_disc(3);  // one UV per vertex: the outline is the 3D boundary
  const MatrixX2i o = uv_outline(m);
  EXPECT_EQ(o.rows(), 4 * 3);
  const std::vector<std::vector<int>> loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 12u);
  for (Eigen::Index e = 0; e < o.rows(); ++e) {
    EXPECT_LT(o(e, 0), o(e, 1));
    if (e > 0) {
      EXPECT_TRUE(o(e - 1, 0) < o(e, 0) || (o(e - 1, 0) == o(e, 0) && o(e - 1, 1) < o(e, 1)));
    }
  }
}

TEST(UvOutline, CubeNetOutlineHasFourteenSides) {
  // Six unit squares joined by five edges in the plane: 6 * 4 - 2 * 5 = 14 sides, although the closed
  // cube has no 3D boundary at all.
  EXPECT_EQ(uv_outline(test::cube_with_seams()).rows(), 14);
  EXPECT_TRUE(boundary_loops(test::cube_with_seams()).empty());
}

TEST(UvOutline, BothSidesOfACutAreOutlineAndRepeatedCornersAreNoEdge) {
  // Two triangles on 3D edge 0-2, cut apart in UV except at corner 0: 6 outline edges, the cut twice.
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  m.UV.resize(5, 2);
  m.UV << 0, 0, 1, 0, 1, 1, -1, 1, -1, 0;
  m.FUV.resize(2, 3);
  m.FUV << 0, 1, 2, 0, 3, 4;
  MatrixX2i expected(6, 2);
  expected << 0, 1, 0, 2, 0, 3, 0, 4, 1, 2, 3, 4;
  EXPECT_EQ(uv_outline(m), expected);
  // A face collapsed in UV (two corners on UV 3) adds nothing: its side 3-3 is no edge and its two
  // other sides are one UV edge used twice.
  m.FUV.row(1) << 0, 3, 3;
  MatrixX2i first(3, 2);
  first << 0, 1, 0, 2, 1, 2;
  EXPECT_EQ(uv_outline(m), first);
}

TEST(UvOutline, EqualsTheSidesUsedOnceInLexicographicOrderOnRandomLayouts) {
  // The definition counted directly (an ordered map of every side) against uv_outline, on random
  // face lists over few UV indices: sides used once, twice, three times and more, and repeated corners.
  std::mt19937 rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    const int nuv = 3 + trial % 17, nf = 1 + trial * 3;
    std::uniform_int_distribution<int> pick(0, nuv - 1);
    TriMesh m;
    m.V = MatrixX3d::Zero(3, 3);
    m.F.resize(nf, 3);
    m.UV = MatrixX2d::Zero(nuv, 2);
    m.FUV.resize(nf, 3);
    std::map<std::pair<int, int>, int> uses;
    for (int f = 0; f < nf; ++f) {
      m.F.row(f) << 0, 1, 2;
      m.FUV.row(f) << pick(rng), pick(rng), pick(rng);
      for (int k = 0; k < 3; ++k) {
        const int a = m.FUV(f, k), b = m.FUV(f, (k + 1) % 3);
        if (a != b) ++uses[{std::min(a, b), std::max(a, b)}];
      }
    }
    std::vector<std::pair<int, int>> expected;
    for (const auto& [side, n] : uses)
      if (n == 1) expected.push_back(side);
    const MatrixX2i o = uv_outline(m);
    ASSERT_EQ(o.rows(), static_cast<Eigen::Index>(expected.size())) << "trial " << trial;
    for (Eigen::Index e = 0; e < o.rows(); ++e) {
      EXPECT_EQ(o(e, 0), expected[static_cast<size_t>(e)].first);
      EXPECT_EQ(o(e, 1), expected[static_cast<size_t>(e)].second);
    }
  }
}

TEST(UvOutline, WithoutUvsEmptyAndBadIndicesRejected) {
  EXPECT_EQ(uv_outline(test::tetrahedron()).rows(), 0);
  TriMesh m = test::unit_square();
  m.FUV(1, 2) = 4;
  EXPECT_THROW(uv_outline(m), InvalidInput);
}

}  // namespace
}  // namespace unfurl
