#include "core/curves/draw_surface_curve.h"

#include <gtest/gtest.h>

#include "core/curves/curve_meshes.h"
#include "core/curves/surface_projection.h"
#include "core/error.h"
#include "core/io/io_test_helpers.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

TEST(DrawSurfaceCurve, JoinsPicksByShortestEdgePathsKeepingTheOpenEndsWherePicked) {
  const TriMesh m = test::jittered_plane(20, 20.0, 0.3, 2);
  const MeshGraph g = mesh_graph(m);
  const TriangleGrid grid = triangle_grid(m);
  const SurfacePoint p0 = project_to_surface(grid, {2.3, 3.4, 0}).point, p1 = project_to_surface(grid, {10.2, 15.7, 0}).point,
                     p2 = project_to_surface(grid, {17.5, 4.1, 0}).point;
  const SurfaceCurve c = draw_surface_curve(g, {p0, p1, p2}, false, "seam");
  EXPECT_EQ(c.name, "seam");
  EXPECT_NO_THROW(check_surface_curves(m, SurfaceCurveSet{m.num_vertices(), {c}}, "drawn"));
  EXPECT_TRUE(position(m, c.points.front()).isApprox(Eigen::Vector3d(2.3, 3.4, 0)));
  EXPECT_TRUE(position(m, c.points.back()).isApprox(Eigen::Vector3d(17.5, 4.1, 0)));
  // Between its ends the curve runs over vertices only, each joined to the next by an edge.
  for (size_t i = 1; i + 1 < c.points.size(); ++i) ASSERT_EQ(c.points[i].kind, SurfacePoint::Kind::Vertex);
  for (size_t i = 1; i + 2 < c.points.size(); ++i) EXPECT_GE(g.entry(c.points[i].v0, c.points[i + 1].v0), 0);
  // An edge path is at least as long as the straight line and, on this mild jitter, under 1.5 times it.
  const MatrixX3d X = positions(m, c);
  double len = 0;
  for (int i = 0; i + 1 < X.rows(); ++i) len += (X.row(i + 1) - X.row(i)).norm();
  const double straight = (Eigen::Vector3d(10.2, 15.7, 0) - Eigen::Vector3d(2.3, 3.4, 0)).norm() +
                          (Eigen::Vector3d(17.5, 4.1, 0) - Eigen::Vector3d(10.2, 15.7, 0)).norm();
  EXPECT_GE(len, straight - 1e-9);
  EXPECT_LE(len, 1.5 * straight);
}

TEST(DrawSurfaceCurve, AClosedCurveReturnsToItsFirstVertexAndLiesOnTheSphere) {
  const TriMesh m = test::icosphere(3, 10.0);
  const MeshGraph g = mesh_graph(m);
  const TriangleGrid grid = triangle_grid(m);
  std::vector<SurfacePoint> picks;
  for (int k = 0; k < 6; ++k) {
    const double a = 2 * M_PI * k / 6;
    picks.push_back(project_to_surface(grid, {10 * std::cos(a), 10 * std::sin(a), 0.5}).point);
  }
  const SurfaceCurve c = draw_surface_curve(g, picks, true);
  EXPECT_TRUE(c.closed);
  EXPECT_NO_THROW(check_surface_curves(m, SurfaceCurveSet{m.num_vertices(), {c}}, "drawn"));
  EXPECT_GE(g.entry(c.points.back().v0, c.points.front().v0), 0);
  EXPECT_GT(c.points.size(), 30u);  // a loop around the sphere's girth of 63 mm on ~1.2 mm edges
}

TEST(DrawSurfaceCurve, PicksOnTwoComponentsAreRefusedNamingThem) {
  const TriMesh m = test::two_components();
  const MeshGraph g = mesh_graph(m);
  EXPECT_EQ(test::thrown_message<InvalidInput>(
                [&] { draw_surface_curve(g, {SurfacePoint::at_vertex(0), SurfacePoint::at_vertex(5)}, false); }),
            "picks 0 and 1: not joined by any path");
  EXPECT_EQ(test::thrown_message<InvalidInput>(
                [&] { draw_surface_curve(g, {SurfacePoint::at_vertex(0), SurfacePoint::at_vertex(1)}, true); }),
            "curve: a closed curve needs 3 distinct vertices");
}

}  // namespace
}  // namespace unfurl
