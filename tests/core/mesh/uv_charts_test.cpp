#include "core/mesh/uv_charts.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

TEST(UvCharts, CrossShapedCubeNetIsOneChart) {
  const UvCharts c = uv_charts(test::cube_with_seams());
  EXPECT_EQ(c.count, 1);
  EXPECT_EQ(c.chart.maxCoeff(), 0);
}

TEST(UvCharts, PiecesOfAFlatteningAreItsCharts) {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 25, 13);
  FlattenOptions o;
  o.pieces.grow = {0.02, 0.02};
  const Flattening f = flatten_grid(g, "geodesic", o);
  ASSERT_GT(f.num_pieces, 2);
  const UvCharts c = uv_charts(assembled_mesh(f));
  EXPECT_EQ(c.count, f.num_pieces);
  EXPECT_EQ(c.chart, f.piece);  // both numbered in triangle order
}

// Two triangles on one 3D edge 0-2 whose UV layouts share corner 0 only (UV indices 0, 1, 2 and
// 0, 3, 4): the edge is a seam, so they are two charts. Joining by shared UV corner would make one.
TEST(UvCharts, TrianglesTouchingAtOneUvCornerAreTwoCharts) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  m.UV.resize(5, 2);
  m.UV << 0, 0, 1, 0, 1, 1, -1, 1, -1, 0;  // the second triangle turned 90 degrees about UV 0
  m.FUV.resize(2, 3);
  m.FUV << 0, 1, 2, 0, 3, 4;
  const UvCharts c = uv_charts(m);
  EXPECT_EQ(c.count, 2);
  EXPECT_EQ(c.chart, Eigen::Vector2i(0, 1));
  // Sharing the second corner of the edge as well (UV 2 instead of 3) joins them into one chart.
  m.FUV(1, 1) = 2;
  EXPECT_EQ(uv_charts(m).count, 1);
}

TEST(UvCharts, MeshWithoutOrWithBadTextureCoordinatesIsRejected) {
  TriMesh m = test::tetrahedron();
  EXPECT_THROW(uv_charts(m), InvalidInput);
  m = test::cube_with_seams();
  m.FUV(3, 1) = static_cast<int>(m.UV.rows());
  EXPECT_THROW(uv_charts(m), InvalidInput);
}

}  // namespace
}  // namespace unfurl
