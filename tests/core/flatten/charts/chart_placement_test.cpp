// A chart's placement with a reflection (ChartPlacement::mirror, issue 15): p -> R M p + t with
// M = diag(-1, 1) applied before the rotation, carried into the assembled mesh's UVs, and a mirrored
// chart's clockwise triangles are not "flipped".
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

TEST(ChartPlacement, MirrorReflectsTheOwnFrameBeforeTheRotation) {
  const ChartPlacement at{Eigen::Vector2d(10, -3), std::numbers::pi / 2, true};
  EXPECT_NEAR(at.linear().determinant(), -1.0, 1e-15);
  // (2, 1) -> M: (-2, 1) -> R(90 deg): (-1, -2) -> + t: (9, -5).
  EXPECT_NEAR((at.apply(Eigen::Vector2d(2, 1)) - Eigen::Vector2d(9, -5)).norm(), 0.0, 1e-12);
  MatrixX2d P(3, 2);
  P << 2, 1, 0, 0, -4, 7;
  const MatrixX2d Q = at.apply(P);
  for (Eigen::Index i = 0; i < 3; ++i)
    EXPECT_NEAR((Q.row(i).transpose() - at.apply(Eigen::Vector2d(P.row(i).transpose()))).norm(), 0.0, 1e-12);
  const ChartPlacement plain{Eigen::Vector2d(10, -3), std::numbers::pi / 2};
  EXPECT_FALSE(plain.mirror);
  EXPECT_NEAR(plain.linear().determinant(), 1.0, 1e-15);
}

TEST(ChartPlacement, AMirroredChartIsMirroredInTheMeshAndNotFlipped) {
  TriMesh m = test::grid_disc(4);
  m.V *= 100;
  m.UV = m.V.leftCols(2);
  m.FUV = m.F;
  Flattening f = single_chart_flattening("test", m, true);
  ASSERT_TRUE(check_flattening(f).empty());
  f.charts[0].placement = {Eigen::Vector2d(100, 0), 0.0, true};
  const TriMesh placed = assembled_mesh(f);
  for (Eigen::Index v = 0; v < m.UV.rows(); ++v) {
    EXPECT_NEAR(placed.UV(v, 0), 100 - m.UV(v, 0), 1e-12);
    EXPECT_NEAR(placed.UV(v, 1), m.UV(v, 1), 1e-12);
  }
  EXPECT_TRUE(check_flattening(f).empty());  // clockwise in the layout, as its placement says
  // The same clockwise UVs without the flag: every triangle flipped, and the check says so.
  Flattening g = single_chart_flattening("test", placed, true);
  const std::vector<Problem> p = check_flattening(g);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].kind, Problem::Kind::Flipped);
  EXPECT_EQ(p[0].count, m.num_faces());
}

}  // namespace
}  // namespace unfurl
