#include "core/curves/surface_curve.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/io_test_helpers.h"

namespace unfurl {
namespace {

// Two triangles on the unit square: 0(0,0) 1(1,0) 2(1,1) 3(0,1), faces 0-1-2 and 0-2-3, plus a lone
// vertex 4 that belongs to no face.
TriMesh square() {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 5, 5, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  return m;
}

SurfaceCurveSet one(SurfaceCurve c) { return SurfaceCurveSet{5, {std::move(c)}}; }

TEST(SurfaceCurve, PositionsOfVertexEdgeAndFacePointsAreTheirAffineCombinations) {
  const TriMesh m = square();
  EXPECT_TRUE(position(m, SurfacePoint::at_vertex(2)).isApprox(Eigen::Vector3d(1, 1, 0)));
  EXPECT_TRUE(position(m, SurfacePoint::on_edge(1, 2, 0.25)).isApprox(Eigen::Vector3d(1, 0.25, 0)));
  EXPECT_TRUE(position(m, SurfacePoint::in_face(1, Eigen::Vector3d(0.5, 0.25, 0.25))).isApprox(Eigen::Vector3d(0.25, 0.5, 0)));
  SurfaceCurve c{"", false, {SurfacePoint::at_vertex(0), SurfacePoint::on_edge(2, 3, 0.5)}};
  const MatrixX3d X = positions(m, c);
  ASSERT_EQ(X.rows(), 2);
  EXPECT_TRUE(X.row(1).isApprox(Eigen::RowVector3d(0.5, 1, 0)));
}

TEST(SurfaceCurve, ACurveWhoseSegmentsStayInTrianglesIsAccepted) {
  const TriMesh m = square();
  // 0 -> the diagonal's middle (edge 0-2, in both faces) -> inside face 1 -> vertex 3.
  SurfaceCurve c{"ok", false,
                 {SurfacePoint::at_vertex(1), SurfacePoint::on_edge(2, 0, 0.5),
                  SurfacePoint::in_face(1, Eigen::Vector3d(0.2, 0.3, 0.5)), SurfacePoint::at_vertex(3)}};
  EXPECT_NO_THROW(check_surface_curves(m, one(c), "c.json"));
  SurfaceCurve loop{"", true, {SurfacePoint::at_vertex(0), SurfacePoint::at_vertex(1), SurfacePoint::at_vertex(2)}};
  EXPECT_NO_THROW(check_surface_curves(m, one(loop), "c.json"));
}

TEST(SurfaceCurve, FaultsAreNamedWithTheCurveAndThePoint) {
  using test::thrown_message;
  const TriMesh m = square();
  const auto msg = [&](SurfaceCurve c) {
    return thrown_message<InvalidInput>([&] { check_surface_curves(m, one(std::move(c)), "c.json"); });
  };
  EXPECT_EQ(msg({"", false, {SurfacePoint::at_vertex(0), SurfacePoint::at_vertex(9)}}),
            "c.json: curve 0 point 1: vertex 9 is outside the mesh's 0..4");
  EXPECT_EQ(msg({"", false, {SurfacePoint::at_vertex(0), SurfacePoint::on_edge(1, 3, 0.5)}}),
            "c.json: curve 0 point 1: vertices 1 and 3 are not joined by an edge");
  EXPECT_EQ(msg({"", false, {SurfacePoint::at_vertex(0), SurfacePoint::on_edge(1, 2, 1.5)}}),
            "c.json: curve 0 point 1: edge parameter 1.500000 is outside [0, 1]");
  EXPECT_EQ(msg({"", false, {SurfacePoint::in_face(2, Eigen::Vector3d(1, 0, 0)), SurfacePoint::at_vertex(0)}}),
            "c.json: curve 0 point 0: face 2 is outside the mesh's 0..1");
  EXPECT_EQ(msg({"", false, {SurfacePoint::in_face(0, Eigen::Vector3d(0.5, 0.6, 0)), SurfacePoint::at_vertex(0)}}),
            "c.json: curve 0 point 0: barycentric coordinates must be finite, non-negative and sum to 1");
  // Vertex 1 and the middle of edge 2-3 share no triangle: the segment would cross the diagonal off
  // the triangles' interiors.
  EXPECT_EQ(msg({"heel", false, {SurfacePoint::at_vertex(1), SurfacePoint::on_edge(2, 3, 0.5)}}),
            "c.json: curve 0 (heel) point 0: the segment to point 1 leaves the surface (the two points share no triangle)");
  // A lone vertex is in no triangle.
  EXPECT_EQ(msg({"", false, {SurfacePoint::at_vertex(4), SurfacePoint::at_vertex(0)}}),
            "c.json: curve 0 point 0: the segment to point 1 leaves the surface (the two points share no triangle)");
  // The closing segment of a closed curve is checked too: 1 -> 2 -> edge 2-3 middle -> back to 1.
  EXPECT_EQ(msg({"", true, {SurfacePoint::at_vertex(1), SurfacePoint::at_vertex(2), SurfacePoint::on_edge(2, 3, 0.5)}}),
            "c.json: curve 0 point 2: the segment to point 0 leaves the surface (the two points share no triangle)");
  EXPECT_EQ(msg({"", true, {SurfacePoint::at_vertex(1), SurfacePoint::at_vertex(2)}}),
            "c.json: curve 0: a closed curve needs at least 3 points, it has 2");
  EXPECT_EQ(thrown_message<InvalidInput>([&] { check_surface_curves(m, SurfaceCurveSet{7, {}}, "c.json"); }),
            "c.json: the curves were drawn on a mesh of 7 vertices, this mesh has 5");
}

}  // namespace
}  // namespace unfurl
