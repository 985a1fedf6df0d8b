#include "core/mesh/uv_charts.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/flatten/methods.h"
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
  const UvCharts c = uv_charts(f.mesh);
  EXPECT_EQ(c.count, f.num_pieces);
  EXPECT_EQ(c.chart, f.piece);  // both numbered in triangle order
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
