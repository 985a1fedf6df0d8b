#include "core/io/obj.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "core/error.h"
#include "core/io/io_test_helpers.h"
#include "core/mesh/validate.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

using test::expect_same_mesh;
using test::thrown_message;
using test::write_scratch;

TEST(Obj, RoundTripPreservesPositionsFacesAndUvsExactly) {
  TriMesh m = test::cube_with_seams();
  m.V.row(3) << 0.1, 1.0 / 3.0, -2.5e-17;  // digits that need the shortest round-trip form
  m.UV(5, 1) = 1.0 / 7.0;
  const std::string path = test::scratch_dir("obj") + "/cube.obj";
  write_obj(path, m);
  expect_same_mesh(read_obj(path), m, 0.0);
}

TEST(Obj, RoundTripWithoutUvsKeepsUvEmpty) {
  const TriMesh m = test::torus(7, 4);
  const std::string path = test::scratch_dir("obj") + "/torus.obj";
  write_obj(path, m);
  const TriMesh r = read_obj(path);
  expect_same_mesh(r, m, 0.0);
  EXPECT_FALSE(r.has_uv());
}

TEST(Obj, ReadsEveryCornerFormAndNegativeRelativeIndices) {
  const std::string path = write_scratch("obj", "corners.obj",
                                         "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
                                         "f 1/1 2/2 3/3\n"
                                         "f 1/1/1 3/3/1 4/4/1\n"
                                         "f -4/-4 -3/-3 -1/-1\n");
  const TriMesh m = read_obj(path);
  ASSERT_EQ(m.num_faces(), 3);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(0, 1, 3));
  EXPECT_EQ(m.FUV.row(2), Eigen::RowVector3i(0, 1, 3));
  ASSERT_EQ(m.UV.rows(), 4);
  EXPECT_EQ(m.UV(2, 0), 1.0);

  const TriMesh n =
      read_obj(write_scratch("obj", "normals.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"));
  EXPECT_EQ(n.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_FALSE(n.has_uv());
  EXPECT_EQ(n.UV.rows(), 0);
}

TEST(Obj, FanTriangulatesPolygonsFromTheirFirstCorner) {
  const TriMesh m =
      read_obj(write_scratch("obj", "pentagon.obj", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n"));
  ASSERT_EQ(m.num_faces(), 3);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(0, 3, 4));
}

TEST(Obj, IgnoresCommentsGroupsMaterialsSmoothingAndAcceptsCrlf) {
  const std::string text =
      "# comment\r\nmtllib x.mtl\r\no thing\r\ng group\r\nusemtl red\r\ns 1\r\n"
      "v 0 0 0 1.0\r\nv 1 0 0\r\n  v\t0 1 0 0.5 0.5 0.5\r\n\r\nvp 0.5\r\nl 1 2\r\np 1\r\n"
      "f 1 2 3 # trailing comment\r\nsomething_unknown 1 2 3";
  const TriMesh m = read_obj(write_scratch("obj", "crlf.obj", text));
  ASSERT_EQ(m.num_vertices(), 3);
  ASSERT_EQ(m.num_faces(), 1);
  EXPECT_EQ(m.V(2, 1), 1.0);
  const TriMesh cr = read_obj(write_scratch("obj", "cr.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r"));
  EXPECT_EQ(cr.num_faces(), 1);
}

TEST(Obj, ReportsFaceIndexOutOfRangeWithLineNumber) {
  std::string text;
  for (int i = 0; i < 8; ++i) text += "v " + std::to_string(i) + " 0 0\n";
  text += "f 1 2 3\n";
  text += "# line 10\n\n";
  text += "f 1 2 9\n";  // line 12
  const std::string path = write_scratch("obj", "x.obj", text);
  const std::string msg = thrown_message<InvalidInput>([&] { read_obj(path); });
  EXPECT_EQ(msg, path + ": line 12: face index 9 out of range (8 vertices)");
}

TEST(Obj, RejectsIndexZeroRelativeIndexBeforeTheFirstVertexAndBadTextureIndex) {
  const std::string zero = write_scratch("obj", "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_obj(zero); }), "zero.obj",
                        "line 4: face index 0 is invalid");
  const std::string rel = write_scratch("obj", "rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_obj(rel); }), "rel.obj",
                        "face index -4 out of range (3 vertices)");
  const std::string vt = write_scratch("obj", "vt.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/2\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_obj(vt); }), "vt.obj",
                        "texture index 2 out of range (1 texture coordinates)");
  const std::string huge = write_scratch("obj", "huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_obj(huge); }), "huge.obj", "out of range");
}

TEST(Obj, RejectsNonFiniteCoordinates) {
  const std::string nan = write_scratch("obj", "nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(thrown_message<InvalidInput>([&] { read_obj(nan); }),
            nan + ": line 2: vertex 1 has a non-finite coordinate (NaN)");
  const std::string inf = write_scratch("obj", "inf.obj", "v 0 0 -inf\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_obj(inf); }), "inf.obj",
                        "vertex 0 has a non-finite coordinate (-Inf)");
  const std::string big = write_scratch("obj", "big.obj", "v 0 0 1e999\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(big); }), "big.obj", "bad number '1e999'");
  const std::string vt = write_scratch("obj", "vtnan.obj", "v 0 0 0\nvt nan 0\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_obj(vt); }), "vtnan.obj", "non-finite");
}

TEST(Obj, FileProblemsAreIoErrorsNamingTheFile) {
  const std::string dir = test::scratch_dir("obj");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(dir + "/missing.obj"); }), "missing.obj",
                        "cannot open (No such file or directory)");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(dir); }), "obj", "is a directory");
  const std::string empty = write_scratch("obj", "empty.obj", "");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(empty); }), "empty.obj", "empty file");
  const std::string blank = write_scratch("obj", "blank.obj", " \n\t\r\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(blank); }), "blank.obj", "empty file");
  const std::string comments = write_scratch("obj", "comments.obj", "# nothing\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(comments); }), "comments.obj", "no vertices or faces");
  const std::string bad = write_scratch("obj", "bad.obj", "v 0 0 0\nv 1 zero 0\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(bad); }), "bad.obj",
                        "line 2: bad number 'zero' in vertex");
  const std::string shortv = write_scratch("obj", "short.obj", "v 0 0\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(shortv); }), "short.obj", "vertex needs 3 coordinates");
  const std::string two = write_scratch("obj", "two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(two); }), "two.obj", "face with 2 corners");
  const std::string mixed = write_scratch("obj", "mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2 3\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(mixed); }), "mixed.obj",
                        "face mixes corners with and without texture coordinates");
  const std::string partial =
      write_scratch("obj", "partial.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 1 2 3\n");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_obj(partial); }), "partial.obj",
                        "line 6: face has no texture coordinates but earlier faces do");
}

TEST(Obj, ForwardReferencedVerticesAreAccepted) {
  const TriMesh m = read_obj(write_scratch("obj", "forward.obj", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"));
  EXPECT_EQ(m.num_faces(), 1);
  EXPECT_EQ(m.num_vertices(), 3);
}

TEST(Obj, WriteRejectsInvalidMeshesAndUnwritablePaths) {
  const std::string dir = test::scratch_dir("obj");
  TriMesh m = test::unit_square();
  m.F(1, 1) = 5;
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { write_obj(dir + "/bad.obj", m); }), "bad.obj",
                        "face 1 corner 1 has vertex index 5 out of range (4 vertices)");
  m = test::unit_square();
  m.V(2, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { write_obj(dir + "/nan.obj", m); }), "nan.obj",
                        "vertex 2 has a non-finite coordinate (NaN)");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { write_obj(dir + "/no/such/dir/x.obj", test::unit_square()); }),
                        "x.obj", "cannot open for writing");
}

TEST(Obj, ReadsAssimpBoxAsAClosedCube) {
  const std::string dir = test::assimp_models_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  const TriMesh m = read_obj(dir + "/OBJ/box.obj");
  EXPECT_EQ(m.num_vertices(), 8);
  EXPECT_EQ(m.num_faces(), 12);  // 6 quads fanned
  const ValidationReport r = validate(m);
  EXPECT_TRUE(r.closed);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 0);
  EXPECT_TRUE(r.orientation_conflicts.empty());
}

TEST(Obj, EveryAssimpObjLoadsOrFailsWithAOneLineErrorNamingIt) {
  const std::string dir = test::assimp_models_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/OBJ")) {
    if (entry.path().extension() != ".obj") continue;
    const std::string path = entry.path().string();
    try {
      const TriMesh m = read_obj(path);
      EXPECT_TRUE(validate(m).ok()) << path;
      ++loaded;
    } catch (const IoError& e) {
      EXPECT_ONE_LINE_ERROR(e.what(), path, ": ");
    } catch (const InvalidInput& e) {
      EXPECT_ONE_LINE_ERROR(e.what(), path, ": ");
    }
  }
  EXPECT_GE(loaded, 10);
  const std::string formats = dir + "/OBJ/number_formats.obj";
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_obj(formats); }), "number_formats.obj",
                        "bad number '3.1+e2'");
}

}  // namespace
}  // namespace unfurl
