#include "core/io/off.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/io/io_test_helpers.h"
#include "core/mesh/topology.h"
#include "core/mesh/validate.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

using test::expect_same_mesh;
using test::thrown_message;
using test::write_scratch;

TEST(Off, RoundTripPreservesPositionsAndFacesExactlyAndDropsUvs) {
  TriMesh m = test::cube_with_seams();
  m.V(0, 0) = 1.0 / 3.0;
  const std::string path = test::scratch_dir("off") + "/cube.off";
  write_off(path, m);
  const TriMesh r = read_off(path);
  TriMesh expected = m;
  expected.UV.resize(0, 2);
  expected.FUV.resize(0, 3);
  expect_same_mesh(r, expected, 0.0);
}

TEST(Off, ReadsColouredVariantCommentsAndCountsOnTheHeaderLine) {
  const std::string text =
      "# made by hand\n"
      "COFF 4 2 5   # counts on the header line\n"
      "\n"
      "0 0 0 255 0 0 255\n"
      "1 0 0 0 255 0 255   # a comment after a vertex\n"
      "1 1 0 0 0 255 255\n"
      "0 1 0 9 9 9 9\n"
      "3 0 1 2 255 0 0\n"
      "3 0 2 3\n";
  const TriMesh m = read_off(write_scratch("off", "colored.off", text));
  ASSERT_EQ(m.num_vertices(), 4);
  ASSERT_EQ(m.num_faces(), 2);
  EXPECT_EQ(m.V(2, 1), 1.0);
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  const TriMesh n = read_off(
      write_scratch("off", "noff.off", "NOFF\r\n3 1 0\r\n0 0 0 0 0 1\r\n1 0 0 0 0 1\r\n0 1 0 0 0 1\r\n3 0 1 2\r\n"));
  EXPECT_EQ(n.num_faces(), 1);
  const TriMesh st =
      read_off(write_scratch("off", "st.off", "STOFF\n3 1\n0 0 0 0.5 0.5\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"));
  EXPECT_EQ(st.num_faces(), 1);
}

TEST(Off, FanTriangulatesPolygons) {
  const TriMesh m =
      read_off(write_scratch("off", "quad.off", "OFF\n5 1 0\n0 0 0\n2 0 0\n3 1 0\n1 2 0\n-1 1 0\n5 0 1 2 3 4\n"));
  ASSERT_EQ(m.num_faces(), 3);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(0, 3, 4));
}

TEST(Off, ChecksHeaderCountsAgainstContent) {
  const std::string few = write_scratch("off", "few.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(few); }), "few.off",
                        "truncated: file ends before vertex 3 (header declares 4 vertices)");
  const std::string faces = write_scratch("off", "faces.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(faces); }), "faces.off",
                        "truncated: file ends before face 1");
  const std::string extra = write_scratch("off", "extra.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 2\n3 0 1 2\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(extra); }), "extra.off",
                        "line 7: unexpected content after the 1 faces declared in the header");
  const std::string corners = write_scratch("off", "corners.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n4 0 1 2\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(corners); }), "corners.off",
                        "face 0 lists 3 of its 4 corners");
  const std::string huge = write_scratch("off", "huge.off", "OFF\n2000000000 2000000000 0\n0 0 0\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(huge); }), "huge.off", "truncated");
}

TEST(Off, ReportsIndexOutOfRangeAndNonFiniteCoordinates) {
  const std::string idx = write_scratch("off", "idx.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 9\n");
  EXPECT_EQ(thrown_message<InvalidInput>([&] { read_off(idx); }),
            idx + ": line 6: face 0 index 9 out of range (3 vertices)");
  const std::string neg = write_scratch("off", "neg.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 -1 2\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_off(neg); }), "neg.off", "index -1 out of range");
  const std::string nan = write_scratch("off", "y.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 NaN 0\n3 0 1 2\n");
  EXPECT_EQ(thrown_message<InvalidInput>([&] { read_off(nan); }), nan + ": vertex 3 has a non-finite coordinate (NaN)");
  const std::string inf = write_scratch("off", "inf.off", "OFF\n3 1 0\n0 0 0\ninf 0 0\n1 1 0\n3 0 1 2\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_off(inf); }), "inf.off",
                        "vertex 1 has a non-finite coordinate (Inf)");
}

TEST(Off, MalformedFilesAreIoErrorsNamingTheFile) {
  const std::string dir = test::scratch_dir("off");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(dir + "/missing.off"); }), "missing.off", "cannot open");
  const std::string empty = write_scratch("off", "empty.off", "");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(empty); }), "empty.off", "empty file");
  const std::string header = write_scratch("off", "header.off", "PLY\n3 1 0\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(header); }), "header.off", "not an OFF file");
  const std::string four = write_scratch("off", "four.off", "4OFF\n3 1 0\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(four); }), "four.off", "unsupported OFF variant '4OFF'");
  const std::string binary = write_scratch("off", "binary.off", "OFF BINARY\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(binary); }), "binary.off",
                        "binary OFF is not supported");
  const std::string counts = write_scratch("off", "counts.off", "OFF\n3 x 0\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(counts); }), "counts.off", "bad face count 'x'");
  const std::string number = write_scratch("off", "number.off", "OFF\n3 1 0\n0 0 0\n1 0 zero\n1 1 0\n3 0 1 2\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(number); }), "number.off",
                        "line 4: bad number 'zero' in vertex 1");
  const std::string two = write_scratch("off", "two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n2 0 1\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(two); }), "two.off", "face 0 has 2 corners");
  const std::string only_header = write_scratch("off", "only_header.off", "OFF\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_off(only_header); }), "only_header.off", "truncated");
}

TEST(Off, EmptyMeshRoundTrips) {
  const std::string path = test::scratch_dir("off") + "/empty_mesh.off";
  write_off(path, TriMesh{});
  const TriMesh r = read_off(path);
  EXPECT_EQ(r.num_vertices(), 0);
  EXPECT_EQ(r.num_faces(), 0);
}

TEST(Off, ReadsCgalNefertitiAsOneComponentWithOneBoundaryLoop) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  const TriMesh m = read_off(dir + "/nefertiti.off");
  EXPECT_EQ(m.num_vertices(), 299);
  EXPECT_EQ(m.num_faces(), 562);
  const ValidationReport r = validate(m);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.num_components, 1);
  EXPECT_EQ(r.boundary_loop_lengths.count, 1u);
  EXPECT_EQ(r.euler_characteristic, 1);  // a disc
  EXPECT_TRUE(r.non_manifold_edges.empty());
  EXPECT_TRUE(r.orientation_conflicts.empty());
  EXPECT_EQ(boundary_loops(m).size(), 1u);
}

TEST(Off, ReadsCgalColouredMeshesAndClosedSurfaces) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  const TriMesh colors = read_off(dir + "/mesh_with_colors.off");  // comments before a COFF header
  EXPECT_GT(colors.num_faces(), 0);
  const ValidationReport knot = validate(read_off(dir + "/knot1.off"));
  EXPECT_TRUE(knot.closed);
  ASSERT_TRUE(knot.genus.has_value());
  EXPECT_EQ(*knot.genus, 1);  // a knotted torus
}

TEST(Off, EveryCgalMeshLoadsOrFailsWithAOneLineErrorNamingIt) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".off" || entry.file_size() > 4'000'000) continue;
    const std::string path = entry.path().string();
    try {
      const TriMesh m = read_off(path);
      EXPECT_TRUE(validate(m).ok()) << path;
      ++loaded;
    } catch (const IoError& e) {
      EXPECT_ONE_LINE_ERROR(e.what(), path, ": ");
    } catch (const InvalidInput& e) {
      EXPECT_ONE_LINE_ERROR(e.what(), path, ": ");
    }
  }
  EXPECT_GE(loaded, 100);
}

}  // namespace
}  // namespace unfurl
