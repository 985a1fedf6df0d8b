#include "core/io/ply.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/io/io_test_helpers.h"
#include "core/io/mesh_file.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

using test::expect_same_mesh;
using test::thrown_message;
using test::write_scratch;

/// Writes the body of a PLY file in one of its three formats, value by value.
class PlyBody {
 public:
  explicit PlyBody(std::string format) : format_(std::move(format)) {}
  /// Appends x as the PLY type `type` (ASCII: as text, then a space).
  void put(const std::string& type, double x) {
    if (format_ == "ascii") {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g ", x);
      out_ += buf;
      return;
    }
    unsigned char b[8];
    std::size_t n = 0;
    auto raw = [&](const auto v) {
      n = sizeof v;
      std::memcpy(b, &v, n);
    };
    if (type == "uint8") raw(static_cast<std::uint8_t>(x));
    if (type == "int32") raw(static_cast<std::int32_t>(x));
    if (type == "char") raw(static_cast<std::int8_t>(x));
    if (type == "uchar") raw(static_cast<std::uint8_t>(x));
    if (type == "short") raw(static_cast<std::int16_t>(x));
    if (type == "ushort") raw(static_cast<std::uint16_t>(x));
    if (type == "int") raw(static_cast<std::int32_t>(x));
    if (type == "uint") raw(static_cast<std::uint32_t>(x));
    if (type == "float") raw(static_cast<float>(x));
    if (type == "double") raw(x);
    if (format_ == "binary_big_endian")
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    out_.append(reinterpret_cast<const char*>(b), n);
  }
  void end_line() {
    if (format_ == "ascii") out_ += "\n";
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string format_;
  std::string out_;
};

/// A square pyramid as PLY: 5 vertices (double x, float y, short z, float nx ignored, uchar red
/// ignored, float s/t texture coordinates), a quad base and 4 triangles (list uchar int vertex_indices,
/// then a per-face list of texcoords, ignored), and an element `edge` after the faces (skipped).
std::string pyramid_ply(const std::string& format, const std::string& count_type = "uchar",
                        const std::string& index_type = "int", const std::string& list_name = "vertex_indices") {
  std::string h = "ply\nformat " + format + " 1.0\ncomment made in the test\nobj_info pyramid\n";
  h += "element vertex 5\nproperty double x\nproperty float y\nproperty short z\nproperty float nx\n"
       "property uchar red\nproperty float s\nproperty float t\n";
  h += "element face 5\nproperty list " + count_type + " " + index_type + " " + list_name +
       "\nproperty list uchar float texcoord\n";
  h += "element edge 1\nproperty int vertex1\nproperty list uchar int more\nend_header\n";
  PlyBody b(format);
  const double V[5][3] = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {1, 1, 3}};
  for (int v = 0; v < 5; ++v) {
    b.put("double", V[v][0]);
    b.put("float", V[v][1]);
    b.put("short", V[v][2]);
    b.put("float", 0.25);
    b.put("uchar", 200);
    b.put("float", V[v][0] / 2);
    b.put("float", V[v][1] / 4);
    b.end_line();
  }
  const std::vector<std::vector<int>> faces = {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  for (const auto& f : faces) {
    b.put(count_type, static_cast<double>(f.size()));
    for (int i : f) b.put(index_type, i);
    b.put("uchar", 2);
    b.put("float", 0.5);
    b.put("float", 0.5);
    b.end_line();
  }
  b.put("int", 7);
  b.put("uchar", 2);
  b.put("int", 1);
  b.put("int", 2);
  b.end_line();
  return h + b.bytes();
}

TriMesh pyramid() {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0, 1, 1, 3;
  m.F.resize(6, 3);
  m.F << 0, 3, 2, 0, 2, 1, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4;
  m.UV.resize(5, 2);
  m.UV << 0, 0, 1, 0, 1, 0.5, 0, 0.5, 0.5, 0.25;
  m.FUV = m.F;
  return m;
}

TEST(Ply, AsciiLittleAndBigEndianGiveTheSameMesh) {
  const TriMesh expected = pyramid();
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    SCOPED_TRACE(format);
    expect_same_mesh(read_ply(write_scratch("ply", format + ".ply", pyramid_ply(format))), expected, 0.0);
  }
  expect_same_mesh(read_mesh(write_scratch("ply", "PYRAMID.PLY", pyramid_ply("ascii"))), expected, 0.0);
}

TEST(Ply, AnyCountAndIndexTypeAndEitherListName) {
  const TriMesh expected = pyramid();
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"})
    for (const auto& [count, index] : {std::pair{"uchar", "int"},
                                       {"char", "uint"},
                                       {"ushort", "short"},
                                       {"int", "ushort"},
                                       {"uint", "uchar"},
                                       {"uint8", "int32"}}) {
      SCOPED_TRACE(format + " " + count + " " + index);
      expect_same_mesh(read_ply_bytes(pyramid_ply(format, count, index, "vertex_index"), "types.ply"), expected, 0.0);
    }
}

TEST(Ply, WithoutTextureCoordinatesUvStaysEmptyAndCrlfHeadersRead) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
      "element face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 "
      "2\r\n";
  const TriMesh m = read_ply_bytes(text, "crlf.ply");
  EXPECT_EQ(m.num_vertices(), 3);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_FALSE(m.has_uv());
  EXPECT_EQ(m.UV.rows(), 0);
}

const char* const kTriangleHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(Ply, MalformedFilesAreOneLineErrorsNamingTheFile) {
  const std::string dir = test::scratch_dir("ply") + "/";
  auto io = [](const std::string& bytes, const std::string& file) {
    const std::string path = write_scratch("ply", file, bytes);
    return thrown_message<IoError>([&] { read_ply(path); });
  };
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  ASSERT_EQ(read_ply_bytes(kTriangleHeader + body, "ok.ply").num_faces(), 1);
  EXPECT_EQ(io("", "empty.ply"), dir + "empty.ply: empty file");
  EXPECT_EQ(io("solid x\n", "notply.ply"),
            dir + "notply.ply: not a PLY file (expected 'ply' on the first line, found 'solid')");
  EXPECT_EQ(io("ply\nformat ascii 1.0\nelement vertex 3\n", "noend.ply"),
            dir + "noend.ply: header has no end_header line");
  EXPECT_EQ(
      io("ply\nformat binary_middle_endian 1.0\nend_header\n", "fmt.ply"),
      dir +
          "fmt.ply: header line 2: unknown format 'binary_middle_endian' (expected ascii, binary_little_endian or "
          "binary_big_endian)");
  EXPECT_EQ(io("ply\nformat ascii 2.0\nend_header\n", "version.ply"),
            dir + "version.ply: header line 2: unsupported PLY version '2.0' (expected 1.0)");
  EXPECT_EQ(io("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n", "type.ply"),
            dir + "type.ply: header line 4: unknown property type 'quad'");
  EXPECT_EQ(io("ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\nend_header\n", "count.ply"),
            dir + "count.ply: header line 4: bad list count type 'float'");
  EXPECT_EQ(io("ply\nformat ascii 1.0\nproperty float x\nend_header\n", "orphan.ply"),
            dir + "orphan.ply: header line 3: property before any element");
  EXPECT_EQ(io("ply\nelement vertex 0\nend_header\n", "nofmt.ply"), dir + "nofmt.ply: header has no format line");
  EXPECT_EQ(
      io("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n", "noz.ply"),
      dir + "noz.ply: vertex element has no property z");
  EXPECT_EQ(
      io("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
         "1 2 3\n",
         "cloud.ply"),
      dir + "cloud.ply: header has no face element (a point cloud?)");
  EXPECT_EQ(io(std::string(kTriangleHeader) + "0 0 0\n1 0 0\n0 1 0\n", "short.ply"),
            dir + "short.ply: truncated: the header's element counts need at least 19 bytes of data, the file has 18");
  EXPECT_EQ(io(std::string(kTriangleHeader) + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "cut.ply"),
            dir + "cut.ply: truncated: file ends inside face 0");
  EXPECT_EQ(io(std::string(kTriangleHeader) + "0 0 0\n1 0 0\n0 one 0\n3 0 1 2\n", "badnum.ply"),
            dir + "badnum.ply: line 12: bad number 'one' in vertex 2");
  EXPECT_EQ(io(std::string(kTriangleHeader) + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "two.ply"),
            dir + "two.ply: line 13: face 0 has 2 corners (at least 3 needed)");
  EXPECT_EQ(io(std::string(kTriangleHeader) + body + "9\n", "extra.ply"),
            dir + "extra.ply: line 14: unexpected '9' after the last element");
  EXPECT_EQ(io(std::string(kTriangleHeader) + "0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n", "negcount.ply"),
            dir + "negcount.ply: line 13: bad list count in face 0");
}

TEST(Ply, HeaderLinesWithAnUnknownKeywordAreSkippedWithANote) {
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string clean = std::string(kTriangleHeader) + body;
  const MeshFileContent plain = read_ply_content(clean, "clean.ply");
  EXPECT_TRUE(plain.notes.empty());
  // One free-text line (Blender 2.47's "Created by ..."), then two more: the mesh is the clean
  // file's, the first line is named and the others counted.
  std::string noted = clean;
  noted.insert(noted.find("element vertex"), "Created by Blender3D 247 - www.blender.org, source file: \n");
  const MeshFileContent one = read_ply_content(noted, "one.ply");
  expect_same_mesh(one.mesh, plain.mesh, 0.0);
  EXPECT_EQ(one.notes,
            std::vector<std::string>{"header line 3 skipped: unknown keyword 'Created' (a comment without 'comment'?)"});
  noted.insert(noted.find("end_header"), "author someone\n\x01\x02 binary junk\n");
  const MeshFileContent three = read_ply_content(noted, "three.ply");
  expect_same_mesh(three.mesh, plain.mesh, 0.0);
  EXPECT_EQ(three.notes, (std::vector<std::string>{
                             "header line 3 skipped: unknown keyword 'Created' (a comment without 'comment'?)",
                             "2 more header lines with an unknown keyword skipped"}));
  // A skipped line is still inside the header: a file without end_header stays refused, and a
  // misspelt keyword leaves its element out, which the reader then names.
  EXPECT_EQ(thrown_message<IoError>([&] { read_ply_bytes("ply\nformat ascii 1.0\nCreated by x\n", "noend.ply"); }),
            "noend.ply: header has no end_header line");
  std::string misspelt = clean;
  misspelt.replace(misspelt.find("element vertex"), 7, "elemnt");
  EXPECT_EQ(thrown_message<IoError>([&] { read_ply_bytes(misspelt, "typo.ply"); }),
            "typo.ply: header line 4: property before any element");
}

TEST(Ply, CountsLargerThanTheFileAreRefusedBeforeAllocating) {
  const std::string h =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(
      thrown_message<IoError>([&] { read_ply_bytes(h + std::string(64, '\0'), "huge.ply"); }),
      "huge.ply: truncated: the header's element counts need at least 96000000001 bytes of data, the file has 64");
  // An element without properties holds nothing, however many: no loop runs over its count.
  const std::string empty_element = "ply\nformat ascii 1.0\nelement nothing 9000000000000000000\n" +
                                    std::string(kTriangleHeader).substr(std::string("ply\nformat ascii 1.0\n").size()) +
                                    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(read_ply_bytes(empty_element, "nothing.ply").num_faces(), 1);
  // A binary list longer than the file is found truncated, item by item, without allocating for it.
  const std::string lh =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty uchar x\nproperty uchar y\nproperty uchar z\n"
      "element face 1\nproperty list uint int vertex_indices\nend_header\n";
  const std::string lb = std::string("\0\0\0\1\0\0\0\1\0", 9) + "\x7f\xff\xff\xff" + std::string(8, '\0');
  EXPECT_EQ(thrown_message<IoError>([&] { read_ply_bytes(lh + lb, "longlist.ply"); }),
            "longlist.ply: truncated: file ends inside face 0");
}

TEST(Ply, IndexOutOfRangeAndNonFiniteAreInvalidInput) {
  EXPECT_EQ(thrown_message<InvalidInput>(
                [&] { read_ply_bytes(std::string(kTriangleHeader) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "range.ply"); }),
            "range.ply: line 13: face 0 index 3 out of range (3 vertices)");
  EXPECT_EQ(thrown_message<InvalidInput>(
                [&] { read_ply_bytes(std::string(kTriangleHeader) + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "neg.ply"); }),
            "neg.ply: line 13: face 0 index -1 out of range (3 vertices)");
  EXPECT_EQ(thrown_message<InvalidInput>(
                [&] { read_ply_bytes(std::string(kTriangleHeader) + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "nan.ply"); }),
            "nan.ply: vertex 1 has a non-finite coordinate (NaN)");
  std::string bin = pyramid_ply("binary_little_endian");
  const float inf = std::numeric_limits<float>::infinity();
  // vertex 0's y (a float after the double x) at the start of the body.
  std::memcpy(&bin[bin.find("end_header\n") + 11 + 8], &inf, 4);
  EXPECT_EQ(thrown_message<InvalidInput>([&] { read_ply_bytes(bin, "inf.ply"); }),
            "inf.ply: vertex 0 has a non-finite coordinate (Inf)");
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

TEST(Ply, EveryAssimpPlyReadsOrFailsWithTheReasonOnOneLine) {
  const std::string dir = test::assimp_models_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  struct Case {
    std::string file;
    int nv, nf;
    bool uv;
    std::string error;  ///< empty: reads
  };
  const std::vector<Case> cases = {
      {"PLY/cube.ply", 8, 12, false, ""},
      {"PLY/cube_binary.ply", 8, 12, false, ""},
      {"PLY/cube_uv.ply", 24, 12, true, ""},
      {"PLY/float-color.ply", 3, 1, false, ""},
      // Blender 2.47 wrote a comment without the keyword 'comment': skipped with a note (below).
      {"PLY/Wuson.ply", 11184, 3732, true, ""},
      // Vertices with a vertex_indices list and no face element; a point cloud.
      {"PLY/issue623.ply", 0, 0, false, "header has no face element (a point cloud?)"},
      {"PLY/points.ply", 0, 0, false, "header has no face element (a point cloud?)"},
      // 70051 vertices of 31 bytes need 2171581 bytes; the file stops 69 bytes short.
      {"PLY/pond.0.ply", 0, 0, false,
       "truncated: the header's element counts need at least 2171581 bytes of data, the file has 2171512"},
      {"invalid/empty.ply", 0, 0, false, "empty file"},
  };
  for (const Case& c : cases) {
    const std::string path = dir + "/" + c.file;
    SCOPED_TRACE(path);
    if (c.error.empty()) {
      const TriMesh m = read_mesh(path);
      EXPECT_EQ(m.num_vertices(), c.nv);
      EXPECT_EQ(m.num_faces(), c.nf);
      EXPECT_EQ(m.has_uv(), c.uv);
    } else {
      EXPECT_EQ(thrown_message<IoError>([&] { read_mesh(path); }), path + ": " + c.error);
    }
  }
  const MeshFileContent wuson = read_mesh_file(dir + "/PLY/Wuson.ply");
  EXPECT_EQ(wuson.notes,
            std::vector<std::string>{"header line 3 skipped: unknown keyword 'Created' (a comment without 'comment'?)"});
  EXPECT_TRUE(read_mesh_file(dir + "/PLY/cube.ply").notes.empty());
  // cube_binary.ply and cube.ply hold the same cube.
  expect_same_mesh(read_ply(dir + "/PLY/cube_binary.ply"), read_ply(dir + "/PLY/cube.ply"), 0.0);
}

TEST(Ply, CgalDemoPointCloudWithAnEmptyFaceElementIsRefused) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo not installed";
  EXPECT_EQ(thrown_message<IoError>([&] { read_mesh(dir + "/b9.ply"); }),
            dir + "/b9.ply: no faces (face element of 0 faces: a point cloud?)");
  const TriMesh t = read_mesh(dir + "/colored_tetra.ply");
  EXPECT_EQ(t.num_vertices(), 4);
  EXPECT_EQ(t.num_faces(), 4);
}

}  // namespace
}  // namespace unfurl
