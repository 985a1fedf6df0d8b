#include "core/mesh/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

using test::bowtie_edge;
using test::grid_disc;
using test::pinched_fans;
using test::tetrahedron;
using test::unit_square;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(Validate, CleanTetrahedronIsOkClosedOrientableGenusZero) {
  const ValidationReport r = validate(tetrahedron());
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.errors().empty());
  EXPECT_TRUE(r.problems().empty());
  EXPECT_TRUE(r.topology_checked);
  EXPECT_EQ(r.num_edges, 6);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.num_components, 1);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.orientable);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 0);
  EXPECT_EQ(r.boundary_loop_lengths.count, 0u);
}

TEST(Validate, TorusHasGenusOneAndTwoTetrahedraHaveGenusZeroInTwoComponents) {
  const ValidationReport t = validate(test::torus(9, 6));
  ASSERT_TRUE(t.genus.has_value());
  EXPECT_EQ(*t.genus, 1);
  EXPECT_EQ(t.euler_characteristic, 0);

  TriMesh two = tetrahedron();
  const TriMesh b = tetrahedron();
  two.V.conservativeResize(8, 3);
  two.V.bottomRows(4) = b.V.rowwise() + Eigen::RowVector3d(5, 0, 0);
  two.F.conservativeResize(8, 3);
  two.F.bottomRows(4) = b.F.array() + 4;
  const ValidationReport r = validate(two);
  EXPECT_EQ(r.num_components, 2);
  EXPECT_EQ(r.euler_characteristic, 4);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 0);
}

TEST(Validate, DiscSummaryHasOneBoundaryLoopAndNoGenus) {
  const ValidationReport r = validate(grid_disc(5));
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.num_boundary_edges, 20);
  ASSERT_EQ(r.boundary_loop_lengths.count, 1u);
  EXPECT_EQ(r.boundary_loop_lengths.items[0], 20);
  EXPECT_EQ(r.num_components, 1);
  EXPECT_EQ(r.euler_characteristic, 1);
  EXPECT_FALSE(r.closed);
  EXPECT_FALSE(r.genus.has_value());
}

TEST(Validate, ReportsFaceIndexOutOfRangeWithFaceCornerAndValueAndSkipsTopology) {
  TriMesh m = unit_square();
  m.F(1, 2) = 9;
  m.F(0, 0) = -3;
  const ValidationReport r = validate(m);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.topology_checked);
  ASSERT_EQ(r.face_index_errors.count, 2u);
  EXPECT_EQ(r.face_index_errors.items[0].face, 0);
  EXPECT_EQ(r.face_index_errors.items[0].corner, 0);
  EXPECT_EQ(r.face_index_errors.items[0].value, -3);
  EXPECT_EQ(r.face_index_errors.items[1].face, 1);
  EXPECT_EQ(r.face_index_errors.items[1].corner, 2);
  EXPECT_EQ(r.face_index_errors.items[1].value, 9);
  ASSERT_EQ(r.errors().size(), 1u);
  EXPECT_TRUE(contains(r.errors()[0], "2 face indices out of range")) << r.errors()[0];
  EXPECT_TRUE(r.problems().empty());
  m.F(1, 1) = std::numeric_limits<int>::max();
  EXPECT_EQ(validate(m).face_index_errors.count, 3u);
}

TEST(Validate, ReportsUvIndexOutOfRangeAndFuvShape) {
  TriMesh m = unit_square();
  m.FUV(1, 1) = 4;
  ValidationReport r = validate(m);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.uv_index_errors.count, 1u);
  EXPECT_EQ(r.uv_index_errors.items[0].face, 1);
  EXPECT_EQ(r.uv_index_errors.items[0].corner, 1);
  EXPECT_EQ(r.uv_index_errors.items[0].value, 4);
  EXPECT_TRUE(r.topology_checked);  // face indices are fine

  TriMesh short_fuv = unit_square();
  short_fuv.FUV.conservativeResize(1, 3);
  r = validate(short_fuv);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.uv_shape_error, "FUV has 1 rows but F has 2")) << r.uv_shape_error;
}

TEST(Validate, ReportsNonFiniteVertexCoordinateWithVertexAndAxis) {
  TriMesh m = tetrahedron();
  m.V(2, 1) = std::numeric_limits<double>::quiet_NaN();
  m.V(3, 2) = -std::numeric_limits<double>::infinity();
  const ValidationReport r = validate(m);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.non_finite_vertices.count, 2u);
  EXPECT_EQ(r.non_finite_vertices.items[0].vertex, 2);
  EXPECT_EQ(r.non_finite_vertices.items[0].coordinate, 1);
  EXPECT_TRUE(std::isnan(r.non_finite_vertices.items[0].value));
  EXPECT_EQ(r.non_finite_vertices.items[1].vertex, 3);
  EXPECT_EQ(r.non_finite_vertices.items[1].coordinate, 2);
  EXPECT_TRUE(contains(r.errors()[0], "vertex 2 has a non-finite y coordinate (NaN)")) << r.errors()[0];
  EXPECT_TRUE(r.degenerate_faces.empty());  // faces touching bad vertices are not measured
}

TEST(Validate, ReportsRepeatedIndexAndZeroAreaFaces) {
  TriMesh m = grid_disc(2);
  m.F.row(0) << 0, 0, 1;
  m.V.row(4) << 0, 0.25, 0;  // vertex 4 on segment 0-3: face 1 = (0,4,3) has zero area
  const ValidationReport r = validate(m);
  ASSERT_GE(r.degenerate_faces.count, 2u);
  EXPECT_EQ(r.degenerate_faces.items[0].face, 0);
  EXPECT_EQ(r.degenerate_faces.items[0].kind, Degeneracy::repeated_index);
  bool zero_area = false;
  for (const auto& d : r.degenerate_faces.items) zero_area |= d.kind == Degeneracy::zero_area;
  EXPECT_TRUE(zero_area);
  EXPECT_FALSE(r.genus.has_value());
}

TEST(Validate, DegenerateAreaIsRelativeToTheBoundingBox) {
  TriMesh tiny = tetrahedron();
  tiny.V *= 1e-9;  // small but perfectly shaped
  EXPECT_TRUE(validate(tiny).degenerate_faces.empty());

  TriMesh sliver = unit_square();
  sliver.V.row(2) << 1, 1e-7, 0;  // face (0,1,2) area 5e-8 of a 1 x 1 box
  EXPECT_TRUE(validate(sliver).degenerate_faces.empty());
  ValidateOptions strict;
  strict.degenerate_area_tolerance = 1e-6;
  const ValidationReport r = validate(sliver, strict);
  ASSERT_EQ(r.degenerate_faces.count, 1u);
  EXPECT_EQ(r.degenerate_faces.items[0].face, 0);
  EXPECT_NEAR(r.degenerate_faces.items[0].area, 5e-8, 1e-15);
  EXPECT_NEAR(r.degenerate_area_threshold, 1e-6 * 2.0, 1e-12);
}

TEST(Validate, ReportsNonManifoldEdgeWithItsFaces) {
  const ValidationReport r = validate(bowtie_edge());
  EXPECT_TRUE(r.ok());
  ASSERT_EQ(r.non_manifold_edges.count, 1u);
  EXPECT_EQ(r.non_manifold_edges.items[0].a, 0);
  EXPECT_EQ(r.non_manifold_edges.items[0].b, 1);
  EXPECT_EQ(r.non_manifold_edges.items[0].faces, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(r.non_manifold_vertices.empty());  // faces around 0 and 1 are joined through the edge
  ASSERT_FALSE(r.problems().empty());
  EXPECT_TRUE(contains(r.problems()[0], "1 non-manifold edge (first: edge 0-1 in faces 0, 1, 2)")) << r.problems()[0];
}

TEST(Validate, ReportsPinchedVertexAsNonManifoldWithTwoFans) {
  const ValidationReport r = validate(pinched_fans());
  ASSERT_EQ(r.non_manifold_vertices.count, 1u);
  EXPECT_EQ(r.non_manifold_vertices.items[0].vertex, 0);
  EXPECT_EQ(r.non_manifold_vertices.items[0].fans, 2);
  EXPECT_TRUE(r.non_manifold_edges.empty());
  EXPECT_EQ(r.num_components, 2);
  EXPECT_EQ(r.boundary_loop_lengths.count, 2u);
}

TEST(Validate, ReportsFlippedFaceAsOrientationConflictButStillOrientable) {
  TriMesh m = unit_square();
  m.F.row(1) << 0, 3, 2;
  const ValidationReport r = validate(m);
  ASSERT_EQ(r.orientation_conflicts.count, 1u);
  const OrientationConflict& c = r.orientation_conflicts.items[0];
  EXPECT_EQ(c.a, 0);
  EXPECT_EQ(c.b, 2);
  EXPECT_EQ(c.face0, 0);
  EXPECT_EQ(c.face1, 1);
  EXPECT_TRUE(r.orientable);
}

TEST(Validate, MoebiusStripIsNotOrientable) {
  const ValidationReport r = validate(test::moebius_strip());
  EXPECT_FALSE(r.orientable);
  EXPECT_GE(r.orientation_conflicts.count, 1u);
  EXPECT_EQ(r.euler_characteristic, 0);
  EXPECT_EQ(r.boundary_loop_lengths.count, 1u);
  bool listed = false;
  for (const auto& p : r.problems()) listed |= p == "not orientable";
  EXPECT_TRUE(listed);
}

TEST(Validate, ReportsIsolatedVerticesAndListsAreCappedButCountsExact) {
  TriMesh m = tetrahedron();
  m.V.conservativeResize(104, 3);
  for (int v = 4; v < 104; ++v) m.V.row(v) << v, 0, 0;
  ValidateOptions opts;
  opts.max_listed = 5;
  const ValidationReport r = validate(m, opts);
  EXPECT_EQ(r.isolated_vertices.count, 100u);
  ASSERT_EQ(r.isolated_vertices.items.size(), 5u);
  EXPECT_EQ(r.isolated_vertices.items[0], 4);
  EXPECT_EQ(r.isolated_vertices.items[4], 8);
  ASSERT_TRUE(r.genus.has_value());  // isolated vertices do not change the genus
  EXPECT_EQ(*r.genus, 0);
  const std::string text = format_report(r, "cloud.obj");
  EXPECT_TRUE(contains(text, "100 isolated vertices")) << text;
  EXPECT_TRUE(contains(text, "... and 95 more")) << text;
}

TEST(Validate, FormatReportNamesTheMeshAndEachFinding) {
  const std::string ok = format_report(validate(tetrahedron()), "tet.off");
  EXPECT_TRUE(contains(ok, "tet.off: 4 vertices, 4 faces, 6 edges, 0 UVs")) << ok;
  EXPECT_TRUE(contains(ok, "genus: 0")) << ok;
  EXPECT_TRUE(contains(ok, "errors: none")) << ok;

  const std::string bad = format_report(validate(bowtie_edge()), "bowtie.obj");
  EXPECT_TRUE(contains(bad, "bowtie.obj")) << bad;
  EXPECT_TRUE(contains(bad, "1 non-manifold edge")) << bad;
  EXPECT_TRUE(contains(bad, "edge 0-1 in faces 0, 1, 2")) << bad;

  TriMesh broken = unit_square();
  broken.F(0, 1) = 12;
  const std::string text = format_report(validate(broken), "broken.obj");
  EXPECT_TRUE(contains(text, "topology not checked")) << text;
  EXPECT_TRUE(contains(text, "face 0 corner 1 has vertex index 12 out of range (4 vertices)")) << text;
}

TEST(Validate, RequireValidIndicesThrowsOneLineNamingTheElement) {
  TriMesh m = unit_square();
  EXPECT_NO_THROW(require_valid_indices(m, "flatten"));
  m.FUV(0, 2) = 8;
  try {
    require_valid_indices(m, "flatten");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "flatten: face 0 corner 2 has UV index 8 out of range (4 UVs)");
  }
  EXPECT_NO_THROW(require_valid_face_indices(m, "flatten"));
  m.F(1, 0) = -1;
  try {
    require_valid_face_indices(m, "mesh.obj");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "mesh.obj: face 1 corner 0 has vertex index -1 out of range (4 vertices)");
  }
  TriMesh no_uv = tetrahedron();
  no_uv.FUV = no_uv.F;
  EXPECT_THROW(require_valid_indices(no_uv, "x"), InvalidInput);
}

TEST(Validate, EmptyMeshIsOkAndNotClosed) {
  const ValidationReport r = validate(TriMesh{});
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.topology_checked);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.num_components, 0);
}

}  // namespace
}  // namespace unfurl
