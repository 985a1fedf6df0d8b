// Faces of a CAD model joined into one piece (src/core/cad/join_faces.h) and flattened by the mesh
// methods through flatten_cad: the models are written as STEP through Open CASCADE and read back.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "cad_fixtures.h"
#include "core/cad/flatten_cad.h"
#include "core/cad/join_faces.h"
#include "core/cad/read_cad_model.h"
#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/mesh/topology.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

CadModel written_and_read(const TopoDS_Shape& shape, const std::string& name) {
  const std::string path = test::scratch_dir("cad_join") + "/" + name;
  test::write_step(shape, path);
  return read_cad_model(path);
}

// The chart's flat coordinates in the layout, turned so that the image of the chart edge whose 3D
// direction is `axis` (unit) lies along y.
MatrixX2d turned_to_axis(const Chart& c, const Eigen::Vector3d& axis) {
  const MatrixX2d P = c.placement.apply(c.mesh.UV);
  for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = c.mesh.F(t, k), b = c.mesh.F(t, (k + 1) % 3);
      const Eigen::Vector3d d = c.mesh.V.row(b) - c.mesh.V.row(a);
      if (d.norm() == 0 || std::abs(d.normalized().dot(axis)) < 1 - 1e-12) continue;
      const Eigen::Vector2d f =
          (P.row(c.mesh.FUV(t, (k + 1) % 3)) - P.row(c.mesh.FUV(t, k))).transpose().normalized() *
          (d.dot(axis) > 0 ? 1 : -1);
      Eigen::Matrix2d R;  // f -> (0, 1)
      R << f.y(), -f.x(), f.x(), f.y();
      return (R * P.transpose()).transpose();
    }
  ADD_FAILURE() << "no chart edge along the axis";
  return P;
}

// The largest relative difference between a triangle edge's flat and 3D lengths.
double max_edge_length_error(const Chart& c) {
  const MatrixX2d P = c.placement.apply(c.mesh.UV);
  double worst = 0;
  for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const double l3 = (c.mesh.V.row(c.mesh.F(t, (k + 1) % 3)) - c.mesh.V.row(c.mesh.F(t, k))).norm();
      const double l2 = (P.row(c.mesh.FUV(t, (k + 1) % 3)) - P.row(c.mesh.FUV(t, k))).norm();
      worst = std::max(worst, std::abs(l2 - l3) / l3);
    }
  return worst;
}

double flat_area(const Chart& c) {
  double a = 0;
  for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t) {
    const Eigen::Vector2d p = c.mesh.UV.row(c.mesh.FUV(t, 0)), q = c.mesh.UV.row(c.mesh.FUV(t, 1)),
                          r = c.mesh.UV.row(c.mesh.FUV(t, 2));
    a += 0.5 * std::abs((q - p).x() * (r - p).y() - (q - p).y() * (r - p).x());
  }
  return a;
}

TEST(JoinFaces, HalfCylindersWeldAlongOneEdgeWithTheSameVerticesOnIt) {
  const CadModel m = written_and_read(test::split_cylinder(20, 50), "split_cylinder.step");
  ASSERT_EQ(m.faces.size(), 2u);
  ASSERT_EQ(m.edges.size(), 2u);  // the two lines x = +-20, y = 0
  const JoinedFaces j = join_faces(m, {0, 1}, {.grid = {33, 9}});
  EXPECT_EQ(j.joined_edges.size(), 1u);
  EXPECT_EQ(j.open_edges.size(), 1u);
  // Both faces sample the line at the same 9 heights: the weld makes them 9 vertices, not 18.
  EXPECT_EQ(j.mesh.num_vertices(), 2 * 33 * 9 - 9);
  EXPECT_EQ(j.mesh.num_faces(), 2 * 2 * 32 * 8);
  EXPECT_TRUE(j.disc());
  EXPECT_EQ(j.boundary_loops, 1);
  // A half tube opened along the other line: 64 chords round, the rulings x = +-20 on both ends.
  const EdgeTopology topo = edge_topology(j.mesh);
  int boundary = 0;
  for (int e = 0; e < topo.num_edges(); ++e) boundary += topo.valence(e) == 1;
  EXPECT_EQ(boundary, 2 * 64 + 2 * 8);
}

TEST(JoinFaces, SplitCylinderDevelopsIntoOneRectangleOfTheFullCircumference) {
  const CadModel m = written_and_read(test::split_cylinder(20, 50), "split_cylinder.step");
  const CadFlattening f = flatten_cad(m, "arap", {}, {.grid = {33, 9}, .faces = {}, .join = {{0, 1}}});
  ASSERT_EQ(f.result.charts.size(), 1u);
  ASSERT_EQ(f.joins.size(), 1u);
  EXPECT_EQ(f.result.charts[0].figures.name, "faces 0+1");
  EXPECT_EQ(f.faces[0].join, 0);
  EXPECT_EQ(f.faces[1].first_chart, 0);
  const Chart& c = f.result.charts[0];
  // The sampled cylinder is a polyhedral developable (each quad between two rulings is planar):
  // developed, every edge keeps its length and the piece is the rectangle of 64 chords by h.
  EXPECT_LT(max_edge_length_error(c), 1e-6);
  const double chords = 64 * 2 * 20 * std::sin(std::numbers::pi / 64);
  const MatrixX2d P = turned_to_axis(c, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(P.col(0).maxCoeff() - P.col(0).minCoeff(), chords, 1e-5 * chords);
  EXPECT_NEAR(P.col(1).maxCoeff() - P.col(1).minCoeff(), 50, 1e-5 * 50);
  EXPECT_NEAR(flat_area(c), chords * 50, 1e-5 * chords * 50);
  // The line left open is the one seam, as long on both sides as in 3D; the welded one is none.
  ASSERT_EQ(f.seams.size(), 1u);
  EXPECT_EQ(f.seams[0].edge, f.joins[0].open_edges[0]);
  for (double l : f.seams[0].flat_mm) EXPECT_NEAR(l, 50, 1e-5 * 50);
  EXPECT_TRUE(check_flattening(f.result).empty());
}

TEST(JoinFaces, BoxFacesJoinIntoALatinCrossWhoseAreasAddUp) {
  const double L = 20;
  const CadModel m = written_and_read(test::box_solid(L, L, L), "cube.step");
  ASSERT_EQ(m.faces.size(), 6u);
  ASSERT_EQ(m.edges.size(), 12u);
  const CadFlattening f =
      flatten_cad(m, "arap", {}, {.grid = {9, 9}, .faces = {}, .join = {{0, 1, 2, 3, 4, 5}}});
  ASSERT_EQ(f.result.charts.size(), 1u);
  ASSERT_EQ(f.joins.size(), 1u);
  EXPECT_EQ(f.joins[0].joined_edges.size(), 5u);  // a spanning tree of six faces
  EXPECT_EQ(f.joins[0].open_edges.size(), 7u);
  EXPECT_TRUE(f.joins[0].disc);
  const Chart& c = f.result.charts[0];
  EXPECT_LT(max_edge_length_error(c), 1e-6);
  EXPECT_NEAR(flat_area(c), 6 * L * L, 1e-6 * 6 * L * L);
  // Breadth-first from face 0: its four neighbours round it and the opposite face on one of them,
  // the Latin cross of 3 x 4 squares (turned to a cube edge's image, its box is 3L by 4L).
  for (const Eigen::Vector3d axis : {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()}) {
    bool along = false;
    for (Eigen::Index r = 0; r + 1 < c.mesh.V.rows() && !along; ++r) along = std::abs((c.mesh.V.row(r + 1) - c.mesh.V.row(r)).normalized().dot(axis)) > 1 - 1e-12;
    if (!along) continue;
    const MatrixX2d P = turned_to_axis(c, axis);
    const double w = P.col(0).maxCoeff() - P.col(0).minCoeff(), h = P.col(1).maxCoeff() - P.col(1).minCoeff();
    EXPECT_NEAR(std::min(w, h), 3 * L, 1e-5 * L);
    EXPECT_NEAR(std::max(w, h), 4 * L, 1e-5 * L);
    break;
  }
  // Each face keeps its square's area within the piece.
  double total = 0;
  for (const CadFaceResult& r : f.faces) {
    EXPECT_EQ(r.join, 0);
    EXPECT_GT(r.flat_outline_mm, 0);
    EXPECT_NEAR(r.flat_outline_mm, 4 * L, 1e-5 * L) << "face " << r.face;
    total += r.flat_outline_mm;
  }
  EXPECT_NEAR(total, 24 * L, 1e-4 * L);
  // The seven edges left open are the seams, each L long on both of its sides.
  ASSERT_EQ(f.seams.size(), 7u);
  for (const CadSeam& s : f.seams)
    for (double l : s.flat_mm) EXPECT_NEAR(l, L, 1e-5 * L) << "edge " << s.edge;
  EXPECT_TRUE(check_flattening(f.result).empty());
}

TEST(JoinFaces, ATrimmedTopWeldsToItsLateralFaceAtEveryPointOfTheirEdge) {
  const CadModel m = written_and_read(test::half_cylinder_with_top(25, 40), "half_cylinder.step");
  ASSERT_EQ(m.faces.size(), 2u);
  ASSERT_EQ(m.edges.size(), 1u);  // the top half circle
  const CadEdge& e = m.edges[0];
  const JoinedFaces j = join_faces(m, {0, 1}, {.grid = {33, 17}});
  EXPECT_TRUE(j.disc());
  EXPECT_TRUE(j.open_edges.empty());
  // The half disc is trimmed (its (u,v) box is the square round the circle): its cut points on the
  // circle and the lateral face's grid points there are one set, so no boundary edge of the joined
  // mesh runs along the circle but at its two ends (where the clipped half disc cuts the corner of
  // its trim by a chord: clip_to_trim cuts a triangle's side at one crossing).
  const EdgeTopology topo = edge_topology(j.mesh);
  int along = 0;
  for (int k = 0; k < topo.num_edges(); ++k) {
    if (topo.valence(k) != 1) continue;
    const CadEdgePoint p = e.nearest(0.5 * (j.mesh.V.row(topo.E(k, 0)) + j.mesh.V.row(topo.E(k, 1))).transpose());
    const CadEdgePoint p0 = e.nearest(j.mesh.V.row(topo.E(k, 0)).transpose());
    const CadEdgePoint p1 = e.nearest(j.mesh.V.row(topo.E(k, 1)).transpose());
    const bool at_end = std::min({p0.t, p1.t, 1 - p0.t, 1 - p1.t}) < 1e-9;
    along += p.distance_mm < 0.1 && !at_end;
  }
  EXPECT_EQ(along, 0);
  // Joined, the two faces are one piece to the method: cut only where its automatic pieces cut it.
  const CadFlattening f = flatten_cad(m, "arap", {}, {.grid = {33, 17}, .faces = {}, .join = {{0, 1}}});
  EXPECT_TRUE(f.seams.empty());
  EXPECT_EQ(f.joins[0].joined_edges, std::vector<int>{0});
  EXPECT_TRUE(check_flattening(f.result).empty());
}

TEST(JoinFaces, AClosedJoinIsNoDiscAndSaysSo) {
  const CadModel m = written_and_read(test::cylinder_solid(20, 50), "cylinder.step");
  ASSERT_EQ(m.faces.size(), 3u);
  const JoinedFaces j = join_faces(m, {0, 1, 2}, {.grid = {17, 9}});
  EXPECT_FALSE(j.disc());
  EXPECT_EQ(j.boundary_loops, 0);  // the lateral tube closed by its two discs: a sphere
  EXPECT_EQ(j.euler_characteristic, 2);
  EXPECT_EQ(j.joined_edges.size(), 2u);
  const CadFlattening f = flatten_cad(m, "lscm", {}, {.grid = {17, 9}, .faces = {}, .join = {{0, 1, 2}}});
  bool said = false;
  for (const std::string& n : f.result.notes) said = said || n.find("no disc") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_FALSE(f.joins[0].disc);
}

TEST(JoinFaces, RefusesFacesThatShareNoEdgeOrAreGivenTwiceOrAlone) {
  const CadModel m = written_and_read(test::box_solid(30, 20, 10), "box.step");
  int a = -1, b = -1;  // two opposite faces: no edge in common
  for (int p = 0; p < 6 && a < 0; ++p)
    for (int q = p + 1; q < 6 && a < 0; ++q) {
      bool shared = false;
      for (const CadEdge& e : m.edges)
        shared = shared || (std::count(e.faces.begin(), e.faces.end(), p) && std::count(e.faces.begin(), e.faces.end(), q));
      if (!shared) a = p, b = q;
    }
  ASSERT_GE(a, 0);
  auto message = [&](const std::vector<int>& faces) {
    try {
      join_faces(m, faces, {.grid = {9, 9}});
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({a, b}).find("face " + std::to_string(b) + " shares no edge with face(s) " + std::to_string(a)),
            std::string::npos)
      << message({a, b});
  EXPECT_NE(message({a, a}).find("is given twice"), std::string::npos);
  EXPECT_NE(message({a}).find("two faces or more"), std::string::npos);
  EXPECT_NE(message({a, 9}).find("face 9 is not in the model"), std::string::npos);
  EXPECT_THROW(flatten_cad(m, "arap", {}, {.grid = {9, 9}, .faces = {}, .join = {{0, 1}, {1, 2}}}), InvalidInput);
  // A method for sampled surfaces only refuses a join: it is a mesh.
  EXPECT_THROW(flatten_cad(m, "revolution", {}, {.grid = {9, 9}, .faces = {}, .join = {{0, 1}}}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
