#include "mesh_picking.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "draft_curve.h"
#include "support/small_meshes.h"

namespace unfurl::viewer {
namespace {

Ray down_at(double x, double y) { return Ray{glm::dvec3(x, y, 5.0), glm::dvec3(0, 0, -1)}; }

TEST(PickMesh, HitsTheTriangleUnderTheRayWithItsBarycentricWeights) {
  const TriMesh m = test::grid_disc(4);  // squares of 0.25
  const std::optional<MeshHit> hit = pick_mesh(m, down_at(0.30, 0.78));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 5.0, 1e-12);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    p += hit->weight[static_cast<size_t>(k)] * m.V.row(m.F(hit->face, k)).transpose();
    sum += hit->weight[static_cast<size_t>(k)];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR((p - Eigen::Vector3d(0.30, 0.78, 0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(nearest_corner(m, *hit), 3 * 5 + 1);  // (0.25, 0.75), weight 0.8
  EXPECT_FALSE(pick_mesh(m, down_at(1.5, 0.5)));  // beside the square
}

TEST(PickMesh, TakesTheNearestOfTwoLayers) {
  TriMesh m = test::grid_disc(2);
  TriMesh top = m;
  top.V.col(2).setConstant(1.0);
  TriMesh both;
  both.V.resize(m.V.rows() * 2, 3);
  both.V << m.V, top.V;
  both.F.resize(m.F.rows() * 2, 3);
  both.F << m.F, (m.F.array() + static_cast<int>(m.V.rows())).matrix();
  const std::optional<MeshHit> hit = pick_mesh(both, down_at(0.4, 0.4));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 4.0, 1e-12);
  EXPECT_GE(hit->face, m.num_faces());
}

TEST(PathSegments, JoinConsecutiveVerticesAndMarkersCrossAtTheVertex) {
  const TriMesh m = test::grid_disc(2);
  const std::vector<render::Segment3> s = path_segments(m, {0, 1, 1, 4});
  ASSERT_EQ(s.size(), 2u);  // the repeated vertex gives no zero-length segment
  EXPECT_EQ(s[1][0], Eigen::Vector3d(0.5, 0, 0));
  EXPECT_EQ(s[1][1], Eigen::Vector3d(0.5, 0.5, 0));
  const std::vector<render::Segment3> x = vertex_marker(m, 4, 0.2);
  ASSERT_EQ(x.size(), 3u);
  for (const render::Segment3& a : x) {
    EXPECT_NEAR(((a[0] + a[1]) / 2 - Eigen::Vector3d(0.5, 0.5, 0)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((a[1] - a[0]).norm(), 0.2, 1e-15);
  }
  EXPECT_THROW(path_segments(m, {0, 9}), InvalidInput);
  EXPECT_THROW(vertex_marker(m, -1, 1.0), InvalidInput);
}

TEST(DraftCurve, ClicksAddVerticesTheLastAgainEndsTheFirstAgainCloses) {
  DraftCurve d;
  EXPECT_EQ(click_vertex(d, 5), DraftStep::added);
  EXPECT_EQ(click_vertex(d, 5), DraftStep::ignored);  // one vertex is no curve yet
  EXPECT_EQ(click_vertex(d, 9), DraftStep::added);
  EXPECT_EQ(click_vertex(d, 9), DraftStep::finished);
  EXPECT_EQ(d.vertices, (std::vector<int>{5, 9}));
  EXPECT_EQ(click_vertex(d, 12), DraftStep::added);
  EXPECT_EQ(click_vertex(d, 5), DraftStep::closed);
  EXPECT_EQ(d.vertices, (std::vector<int>{5, 9, 12, 5}));
  EXPECT_EQ(describe_mesh_curve(draft_mesh_curve(d)), "v:5,9,12,5");
  DraftCurve two;
  click_vertex(two, 1);
  click_vertex(two, 2);
  EXPECT_EQ(click_vertex(two, 1), DraftStep::ignored);  // back to the first after one step: no loop
  EXPECT_EQ(two.vertices, (std::vector<int>{1, 2}));
}

}  // namespace
}  // namespace unfurl::viewer
