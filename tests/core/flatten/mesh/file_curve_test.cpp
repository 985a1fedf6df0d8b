#include <gtest/gtest.h>


#include "core/error.h"
#include "core/flatten/mesh/mesh_curve.h"
#include "core/io/io_test_helpers.h"
#include "core/io/surface_curves_json.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

TEST(FileCurve, ParsesFileAndIndexAndKeepsTheOtherFormsApart) {
  const MeshCurve c = parse_mesh_curve("seams/a:b.json:12");
  EXPECT_EQ(c.kind, MeshCurve::Kind::File);
  EXPECT_EQ(c.file, "seams/a:b.json");
  EXPECT_EQ(c.index, 12);
  EXPECT_EQ(describe_mesh_curve(c), "seams/a:b.json:12");
  EXPECT_TRUE(is_mesh_curve_text("c.json:0"));
  EXPECT_FALSE(is_mesh_curve_text("c.json:"));
  EXPECT_FALSE(is_mesh_curve_text("c.json:x"));
  EXPECT_FALSE(is_mesh_curve_text("u=3"));
  EXPECT_FALSE(is_mesh_curve_text("u=3:9"));  // an isoparametric with a bad range, not curve 9 of a file "u=3"
  EXPECT_FALSE(is_mesh_curve_text("v=2:40"));
  EXPECT_EQ(parse_mesh_curve("v:1,2").kind, MeshCurve::Kind::Vertices);  // not a file called "v"
  EXPECT_THROW(parse_mesh_curve("v:1"), InvalidInput);
}

TEST(FileCurve, TakesTheFilesCurveAtItsPlacesJoinedByShortestPathsAndRefusesAnotherMesh) {
  const TriMesh g = test::grid_disc(4);  // vertex 5 j + i at (i / 4, j / 4)
  const std::string file = test::scratch_dir("file_curve") + "/c.json";
  // Vertex 0, a point on edge 1-6 near 6, vertices 7 and 12; and a closed curve around face 6-7-12.
  SurfaceCurveSet set{g.num_vertices(),
                      {{"open", false,
                        {SurfacePoint::at_vertex(0), SurfacePoint::on_edge(1, 6, 0.9), SurfacePoint::at_vertex(7),
                         SurfacePoint::at_vertex(12)}},
                       {"loop", true, {SurfacePoint::at_vertex(6), SurfacePoint::at_vertex(7), SurfacePoint::at_vertex(12)}}}};
  write_surface_curves(file, set);
  MeshCurve c = parse_mesh_curve(file + ":0");
  load_file_curve(c, g);
  ASSERT_EQ(c.points.size(), 4u);
  EXPECT_TRUE(c.points[1].isApprox(Eigen::Vector3d(0.25, 0.225, 0)));
  // The edge point snaps to vertex 6; consecutive places are neighbours.
  EXPECT_EQ(resolve_mesh_curve(mesh_graph(g), c), (std::vector<int>{0, 6, 7, 12}));
  MeshCurve loop = parse_mesh_curve(file + ":1");
  load_file_curve(loop, g);
  EXPECT_EQ(resolve_mesh_curve(mesh_graph(g), loop), (std::vector<int>{6, 7, 12, 6}));  // closed: back to its start
  MeshCurve missing = parse_mesh_curve(file + ":2");
  EXPECT_EQ(test::thrown_message<InvalidInput>([&] { load_file_curve(missing, g); }),
            file + ": has no curve 2 (it has 2, numbered from 0)");
  MeshCurve other = parse_mesh_curve(file + ":0");
  const TriMesh h = test::grid_disc(3);
  EXPECT_EQ(test::thrown_message<InvalidInput>([&] { load_file_curve(other, h); }),
            file + ": the curves were drawn on a mesh of 25 vertices, this mesh has 16");
  MeshCurve absent = parse_mesh_curve(file + ".gone:0");
  EXPECT_THROW(load_file_curve(absent, g), IoError);
}

}  // namespace
}  // namespace unfurl
