#include "core/io/stl.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.h"
#include "core/io/io_test_helpers.h"
#include "core/io/mesh_file.h"
#include "core/mesh/validate.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

using test::expect_same_mesh;
using test::thrown_message;
using test::write_scratch;

/// The unit tetrahedron with its vertices numbered as STL welding numbers them (by first corner).
TriMesh tetrahedron_in_corner_order() {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1;
  m.F.resize(4, 3);
  m.F << 0, 1, 2, 0, 2, 3, 0, 3, 1, 2, 1, 3;
  return m;
}

std::string ascii_stl(const TriMesh& m, const std::string& eol = "\n") {
  std::string s = "solid tetra" + eol;
  for (int f = 0; f < m.num_faces(); ++f) {
    s += "  facet normal 0 0 0" + eol + "    outer loop" + eol;
    for (int k = 0; k < 3; ++k) {
      const auto v = m.V.row(m.F(f, k));
      s += "      vertex " + std::to_string(v(0)) + " " + std::to_string(v(1)) + " " + std::to_string(v(2)) + eol;
    }
    s += "    endloop" + eol + "  endfacet" + eol;
  }
  return s + "endsolid tetra" + eol;
}

void put_u32(std::string& s, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((x >> (8 * i)) & 0xFF);
}
void put_f32(std::string& s, float f) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, 4);
  put_u32(s, u);
}

/// Binary STL of m's faces, the 80-byte header starting with `header` (space-padded).
std::string binary_stl(const TriMesh& m, const std::string& header = "binary tetrahedron") {
  std::string s = header;
  s.resize(80, ' ');
  put_u32(s, static_cast<std::uint32_t>(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f) {
    for (int c = 0; c < 3; ++c) put_f32(s, 0.0F);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) put_f32(s, static_cast<float>(m.V(m.F(f, k), c)));
    s += std::string(2, '\0');
  }
  return s;
}

TEST(Stl, AsciiAndBinaryGiveTheSameWeldedTetrahedron) {
  const TriMesh expected = tetrahedron_in_corner_order();
  const TriMesh t = test::tetrahedron();  // 4 vertices; STL stores 12 corners
  const TriMesh a = read_stl(write_scratch("stl", "tetra_ascii.stl", ascii_stl(t)));
  const TriMesh b = read_stl(write_scratch("stl", "tetra_binary.stl", binary_stl(t)));
  const TriMesh c = read_stl(write_scratch("stl", "tetra_crlf.stl", ascii_stl(t, "\r\n")));
  expect_same_mesh(a, expected, 0.0);
  expect_same_mesh(b, expected, 0.0);
  expect_same_mesh(c, expected, 0.0);
  EXPECT_TRUE(validate(a).ok());
  EXPECT_EQ(validate(a).genus.value_or(-1), 0);
  // read_mesh takes .stl in any case.
  expect_same_mesh(read_mesh(write_scratch("stl", "TETRA.STL", binary_stl(t))), expected, 0.0);
}

TEST(Stl, BinaryFileBeginningWithSolidIsToldBySize) {
  const TriMesh t = test::tetrahedron();
  const std::string bytes = binary_stl(t, "solid exported by a tool that writes binary");
  ASSERT_EQ(bytes.size(), 84U + 50U * 4U);
  expect_same_mesh(read_stl_bytes(bytes, "solid.stl"), tetrahedron_in_corner_order(), 0.0);
}

TEST(Stl, WeldsExactlyEqualPositionsOnly) {
  // Two facets sharing the edge (1,0,0)-(0,1,0): 6 corners, 4 distinct points; -0 equals +0.
  const std::string two =
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 1 -0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n";
  const TriMesh m = read_stl_bytes(two, "two.stl");
  ASSERT_EQ(m.num_vertices(), 4);
  ASSERT_EQ(m.num_faces(), 2);
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(1, 3, 2));
  // One ulp away is another point: the weld is exact, not a tolerance.
  TriMesh soup;
  soup.V.resize(6, 3);
  const float x = std::nextafter(1.0F, 2.0F);
  soup.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, x, 0, 0, 1, 1, 0, 0, 1, 0;
  soup.F.resize(2, 3);
  soup.F << 0, 1, 2, 3, 4, 5;
  const TriMesh n = read_stl_bytes(binary_stl(soup), "ulp.stl");
  EXPECT_EQ(n.num_vertices(), 5);
  EXPECT_EQ(n.V(3, 0), static_cast<double>(x));
}

TEST(Stl, FacetWithTwoEqualCornersBecomesADegenerateFace) {
  const std::string text =
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n";
  const TriMesh m = read_stl_bytes(text, "degenerate.stl");
  ASSERT_EQ(m.num_faces(), 2);
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(1, 1, 2));
  const ValidationReport r = validate(m);
  ASSERT_EQ(r.degenerate_faces.count, 1U);
  EXPECT_EQ(r.degenerate_faces.items[0].face, 1);
  EXPECT_EQ(r.degenerate_faces.items[0].kind, Degeneracy::repeated_index);
}

TEST(Stl, KeywordsInAnyCaseSeveralSolidsAndPolygonLoopsFanned) {
  const std::string text =
      "SOLID a\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 2 0 0\nVERTEX 2 2 0\nVERTEX 0 2 0\nENDLOOP\n"
      "ENDFACET\nENDSOLID a\nsolid b\nfacet normal 0 0 1 outer loop vertex 5 0 0 vertex 6 0 0 vertex 5 1 0 endloop "
      "endfacet\nendsolid\n";
  const TriMesh m = read_stl_bytes(text, "two_solids.stl");
  ASSERT_EQ(m.num_vertices(), 7);
  ASSERT_EQ(m.num_faces(), 3);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(4, 5, 6));
}

TEST(Stl, MalformedFilesAreOneLineErrorsNamingTheFile) {
  const TriMesh t = test::tetrahedron();
  const std::string bin = binary_stl(t);
  auto io = [](const std::string& bytes, const std::string& file) {
    const std::string path = write_scratch("stl", file, bytes);
    return thrown_message<IoError>([&] { read_stl(path); });
  };
  const std::string dir = test::scratch_dir("stl") + "/";
  EXPECT_EQ(io(bin.substr(0, 150), "truncated.stl"),
            dir +
                "truncated.stl: truncated binary STL: header declares 4 facets (84 + 50 x 4 = 284 bytes), the file "
                "has 150");
  EXPECT_EQ(io(bin + "xx", "trailing.stl"),
            dir +
                "trailing.stl: binary STL with trailing bytes: header declares 4 facets (84 + 50 x 4 = 284 bytes), "
                "the file has 286");
  std::string huge = bin;
  huge[83] = '\x40';  // 0x40000004 facets in a 284-byte file: refused before allocating
  EXPECT_EQ(io(huge, "huge.stl"), dir +
                                      "huge.stl: truncated binary STL: header declares 1073741828 facets (84 + 50 x "
                                      "1073741828 = 53687091484 bytes), the file has 284");
  EXPECT_EQ(io("", "empty.stl"), dir + "empty.stl: empty file");
  EXPECT_EQ(io("hello", "short.stl"),
            dir + "short.stl: not an STL file (5 bytes: shorter than a binary STL header, and no 'solid' keyword)");
  std::string zero = bin.substr(0, 84);
  zero[80] = zero[81] = zero[82] = zero[83] = '\0';
  EXPECT_EQ(io(zero, "zero.stl"), dir + "zero.stl: binary STL with no facets");
  EXPECT_EQ(io("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n",
               "two_corners.stl"),
            dir + "two_corners.stl: line 6: facet 0 has 2 vertices (at least 3 needed)");
  EXPECT_EQ(io("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 zero 0\n", "badnum.stl"),
            dir + "badnum.stl: line 5: bad number 'zero' in a vertex");
  EXPECT_EQ(io("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "cut.stl"),
            dir + "cut.stl: line 5: expected 'vertex' or 'endloop', found 'end of file'");
  EXPECT_EQ(io("solid x\nfacets\n", "keyword.stl"),
            dir + "keyword.stl: line 2: expected 'facet' or 'endsolid', found 'facets'");
  EXPECT_EQ(io("solid x\nendsolid x\n", "none.stl"), dir + "none.stl: no facets");
  // A "solid" file that is neither: both readings are named.
  std::string fake = "solid x\n" + std::string(100, '\x01');
  EXPECT_EQ(io(fake, "fake.stl"), dir +
                                      "fake.stl: truncated binary STL: header declares 16843009 facets (84 + "
                                      "50 x 16843009 = 842150534 bytes), the file has 108 (nor ASCII STL: line 2: "
                                      "expected 'facet' or 'endsolid', found '" +
                                      std::string(40, '?') + "')");
  // A binary STL whose header begins with "solid", cut short: the binary reading comes first.
  const std::string solid_bin = binary_stl(t, "solid binary");
  EXPECT_EQ(io(solid_bin.substr(0, 200), "solid_cut.stl"),
            dir +
                "solid_cut.stl: truncated binary STL: header declares 4 facets (84 + 50 x 4 = 284 bytes), the file has "
                "200 (nor ASCII STL: line 1: file ends before 'endsolid')");
  for (const std::string& m : {io(bin.substr(0, 150), "truncated.stl"), io(fake, "fake.stl")}) {
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(Stl, NonFiniteCoordinateIsInvalidInputNamingTheFacet) {
  TriMesh t = test::tetrahedron();
  t.V(3, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(thrown_message<InvalidInput>([&] { read_stl_bytes(binary_stl(t), "nan.stl"); }),
            "nan.stl: facet 1 has a non-finite coordinate (NaN)");
  const std::string text = "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 inf\n";
  EXPECT_EQ(thrown_message<InvalidInput>([&] { read_stl_bytes(text, "inf.stl"); }),
            "inf.stl: line 5: facet 0 has a non-finite coordinate (Inf)");
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

/// The rows of V sorted lexicographically (to compare vertex sets numbered differently).
std::vector<std::array<double, 3>> sorted_rows(const MatrixX3d& V) {
  std::vector<std::array<double, 3>> r(static_cast<std::size_t>(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) r[static_cast<std::size_t>(i)] = {V(i, 0), V(i, 1), V(i, 2)};
  std::sort(r.begin(), r.end());
  return r;
}

TEST(Stl, AssimpSpiderAsciiAndBinaryGiveTheSameMesh) {
  const std::string dir = test::assimp_models_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  const TriMesh a = read_stl(dir + "/STL/Spider_ascii.stl");
  const TriMesh b = read_stl(dir + "/STL/Spider_binary.stl");
  ASSERT_EQ(a.num_vertices(), 722);
  ASSERT_EQ(a.num_faces(), 1368);
  expect_same_mesh(a, b, 1e-6 * a.V.cwiseAbs().maxCoeff());
  // The file holds 56 facets with two equal corners: kept, reported by validate.
  EXPECT_EQ(validate(a).degenerate_faces.count, 56U);
}

TEST(Stl, CgalSphereStlAndPlyHoldTheSameClosedSphere) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo not installed";
  const TriMesh s = read_stl(dir + "/sphere.stl");
  const TriMesh p = read_mesh(dir + "/sphere.ply");
  ASSERT_EQ(s.num_vertices(), 162);
  ASSERT_EQ(p.num_vertices(), 162);
  EXPECT_EQ(s.num_faces(), 320);
  EXPECT_EQ(p.num_faces(), 320);
  const auto rs = sorted_rows(s.V), rp = sorted_rows(p.V);
  double d = 0;
  for (std::size_t i = 0; i < rs.size(); ++i)
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(rs[i][c] - rp[i][c]));
  EXPECT_LE(d, 1e-6);
  for (const TriMesh* m : {&s, &p}) {
    const ValidationReport r = validate(*m);
    EXPECT_TRUE(r.closed);
    EXPECT_EQ(r.genus.value_or(-1), 0);
  }
  // pig.stl (binary, header of spaces): 16848 facets welded into 8642 vertices, a valid mesh.
  const TriMesh pig = read_mesh(dir + "/pig.stl");
  EXPECT_EQ(pig.num_vertices(), 8642);
  EXPECT_EQ(pig.num_faces(), 16848);
  EXPECT_TRUE(validate(pig).ok());
}

TEST(Stl, EveryAssimpStlReadsAsItsFileSays) {
  const std::string dir = test::assimp_models_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  // vertices, faces after welding.
  const std::vector<std::tuple<std::string, int, int>> files = {
      {"3DSMaxExport.STL", 1042, 2000},        {"Spider_ascii.stl", 722, 1368},
      {"Spider_binary.stl", 722, 1368},        {"Wuson.stl", 2117, 3732},
      {"sphereWithHole.stl", 146, 285},        {"triangle.stl", 3, 1},
      {"triangle_with_empty_solid.stl", 3, 1}, {"triangle_with_two_solids.stl", 6, 2}};
  for (const auto& [name, nv, nf] : files) {
    SCOPED_TRACE(name);
    const TriMesh m = read_mesh(dir + "/STL/" + name);
    EXPECT_EQ(m.num_vertices(), nv);
    EXPECT_EQ(m.num_faces(), nf);
    EXPECT_TRUE(validate(m).ok());
  }
  // formatDetection has no extension (read_mesh refuses it): ASCII STL read as such.
  EXPECT_EQ(read_stl(dir + "/STL/formatDetection").num_faces(), 1);
}

}  // namespace
}  // namespace unfurl
