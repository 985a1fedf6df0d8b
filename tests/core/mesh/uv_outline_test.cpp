#include "core/mesh/uv_outline.h"

#include <gtest/gtest.h>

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

TEST(UvOutline, WithoutUvsEmptyAndBadIndicesRejected) {
  EXPECT_EQ(uv_outline(test::tetrahedron()).rows(), 0);
  TriMesh m = test::unit_square();
  m.FUV(1, 2) = 4;
  EXPECT_THROW(uv_outline(m), InvalidInput);
}

}  // namespace
}  // namespace unfurl
