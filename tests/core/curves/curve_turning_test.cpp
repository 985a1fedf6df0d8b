#include "core/curves/curve_turning.h"

#include <gtest/gtest.h>

#include "core/curves/curve_meshes.h"
#include "core/curves/draw_surface_curve.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

// Vertex (i, j) of grid_disc(n): x = j / n, y = i / n.
int vid(int n, int i, int j) { return i * (n + 1) + j; }

TEST(CurveTurning, AConvexSquareOfGridVerticesTurnsTwoPiInItsFourCorners) {
  const int n = 8;
  const TriMesh m = test::grid_disc(n);
  const MeshGraph g = mesh_graph(m);
  const SurfaceCurve c = draw_surface_curve(
      g, {SurfacePoint::at_vertex(vid(n, 2, 2)), SurfacePoint::at_vertex(vid(n, 2, 6)), SurfacePoint::at_vertex(vid(n, 6, 6)),
          SurfacePoint::at_vertex(vid(n, 6, 2))},
      true);
  const CurveTurning t = surface_curve_turning(g, c);
  EXPECT_NEAR(t.total, 2 * M_PI, 1e-12);
  EXPECT_NEAR(t.length, 4 * 0.5, 1e-12);
  int corners = 0;
  for (int i = 0; i < t.turning.size(); ++i)
    if (t.turning(i) > 1e-9) {
      EXPECT_NEAR(t.turning(i), M_PI / 2, 1e-12);
      ++corners;
    }
  EXPECT_EQ(corners, 4);
}

TEST(CurveTurning, EdgePointsTurnByTheirAngleInTheUnfoldingOfTheirTwoFaces) {
  // Two faces folded by 90 degrees about the edge 0-1 (the x axis): face (0,1,2) in z = 0, face (1,0,3)
  // in the plane y = 0. Unfolded, 3 lands at (0.5, -1): a curve from 2 over the edge's middle to 3 is
  // straight; one to the edge's quarter point turns.
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, 0, -1;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 1, 0, 3;
  const MeshGraph g = mesh_graph(m);
  const SurfacePoint a = SurfacePoint::at_vertex(2), c = SurfacePoint::at_vertex(3);
  EXPECT_NEAR(turning_at(g, a, SurfacePoint::on_edge(0, 1, 0.5), c), 0, 1e-12);
  // At (0.25, 0): directions (-0.25, -1) and (0.25, -1) unfolded: the angle between them.
  EXPECT_NEAR(turning_at(g, a, SurfacePoint::on_edge(0, 1, 0.25), c), 2 * std::atan(0.25), 1e-12);
  // Through vertex 0 the wedge 2-0-3 spans 63.4 + 63.4 degrees of the two faces: pi minus that.
  EXPECT_NEAR(turning_at(g, a, SurfacePoint::at_vertex(0), c), M_PI - 2 * std::atan2(1, 0.5), 1e-12);
}

}  // namespace
}  // namespace unfurl
