#include "core/io/mesh_file.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/io_test_helpers.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

using test::expect_same_mesh;
using test::thrown_message;

TEST(MeshFile, DispatchesByExtensionCaseInsensitively) {
  const TriMesh m = test::cube_with_seams();
  const std::string dir = test::scratch_dir("mesh_file");
  for (const std::string name : {"a.obj", "b.OBJ", "c.gltf", "d.GLTF", "e.glb", "f.GlB"}) {
    write_mesh(dir + "/" + name, m);
    const double tol = name[2] == 'o' || name[2] == 'O' ? 0.0 : 1e-6;
    expect_same_mesh(read_mesh(dir + "/" + name), m, tol);
  }
  TriMesh no_uv = m;
  no_uv.UV.resize(0, 2);
  no_uv.FUV.resize(0, 3);
  for (const std::string name : {"g.off", "h.OFF"}) {
    write_mesh(dir + "/" + name, m);
    expect_same_mesh(read_mesh(dir + "/" + name), no_uv, 0.0);
  }
}

TEST(MeshFile, UnknownOrMissingExtensionIsAnIoError) {
  const std::string dir = test::scratch_dir("mesh_file");
  EXPECT_EQ(thrown_message<IoError>([&] { read_mesh(dir + "/mesh.3ds"); }),
            dir + "/mesh.3ds: unknown mesh format '.3ds' (expected .obj, .off, .gltf, .glb, .stl or .ply)");
  EXPECT_EQ(thrown_message<IoError>([&] { write_mesh(dir + "/mesh.stl", test::tetrahedron()); }),
            dir + "/mesh.stl: unknown mesh format '.stl' (expected .obj, .off, .gltf or .glb)");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { write_mesh(dir + "/mesh", test::tetrahedron()); }), "mesh",
                        "unknown mesh format '(no extension)'");
}

TEST(MeshFile, UnitsScalePositionsIntoMillimetresAndLeaveTextureCoordinates) {
  EXPECT_EQ(millimetres_per_unit(LengthUnit::mm), 1.0);
  EXPECT_EQ(millimetres_per_unit(LengthUnit::cm), 10.0);
  EXPECT_EQ(millimetres_per_unit(LengthUnit::m), 1000.0);
  EXPECT_EQ(millimetres_per_unit(LengthUnit::in), 25.4);
  for (const std::string& n : length_unit_names()) EXPECT_EQ(length_unit_name(*length_unit_from_name(n)), n);
  EXPECT_FALSE(length_unit_from_name("km").has_value());
  EXPECT_FALSE(length_unit_from_name("M").has_value());
  const TriMesh sq = test::unit_square();  // UV = (x, y)
  const std::string path = test::scratch_dir("mesh_file") + "/square.obj";
  write_mesh(path, sq);
  for (const LengthUnit u : {LengthUnit::mm, LengthUnit::cm, LengthUnit::m, LengthUnit::in}) {
    const TriMesh m = read_mesh(path, {.gltf = {}, .units = u});
    EXPECT_TRUE(m.V == sq.V * millimetres_per_unit(u)) << length_unit_name(u);
    EXPECT_TRUE(m.UV == sq.UV) << length_unit_name(u);
    EXPECT_TRUE(m.F == sq.F);
  }
}

TEST(MeshFile, GltfIsWrittenAndReadInMetresOtherFormatsInMillimetres) {
  TriMesh m = test::unit_square();
  m.V *= 250;  // mm
  const std::string dir = test::scratch_dir("mesh_file");
  write_mesh(dir + "/metres.glb", m);
  EXPECT_EQ(default_length_unit(dir + "/metres.glb"), LengthUnit::m);
  EXPECT_EQ(default_length_unit(dir + "/a.GLTF"), LengthUnit::m);
  EXPECT_EQ(default_length_unit(dir + "/a.obj"), LengthUnit::mm);
  const TriMesh stored = read_gltf(dir + "/metres.glb");  // the file's own numbers
  EXPECT_NEAR(stored.V.maxCoeff(), 0.25, 1e-7);
  EXPECT_NEAR(read_mesh(dir + "/metres.glb").V.maxCoeff(), 250, 1e-4);  // default: metres
  EXPECT_NEAR(read_mesh(dir + "/metres.glb", {.gltf = {}, .units = LengthUnit::mm}).V.maxCoeff(), 0.25, 1e-7);
  write_mesh(dir + "/mm.obj", m);
  EXPECT_EQ(read_mesh(dir + "/mm.obj").V.maxCoeff(), 250);
}

TEST(MeshFile, ExtensionIsLowerCasedWithItsDot) {
  EXPECT_EQ(mesh_file_extension("/a/b.c/Mesh.GLB"), ".glb");
  EXPECT_EQ(mesh_file_extension("/a/b.c/mesh"), "");
  EXPECT_EQ(mesh_file_extension("x.tar.OFF"), ".off");
}

TEST(MeshFile, ReadMeshPassesGltfOptions) {
  const std::string path = test::scratch_dir("mesh_file") + "/square.gltf";
  write_mesh(path, test::unit_square());
  MeshReadOptions opts;
  opts.gltf.primitive = 0;
  EXPECT_EQ(read_mesh(path, opts).num_faces(), 2);
  opts.gltf.primitive = 1;
  EXPECT_THROW(read_mesh(path, opts), InvalidInput);
}

TEST(MeshFile, FileHelpersNameTheFileInTheirErrors) {
  const std::string dir = test::scratch_dir("mesh_file");
  write_file_bytes(dir + "/bytes.bin", std::string("a\0b", 3));
  EXPECT_EQ(read_file_bytes(dir + "/bytes.bin"), std::string("a\0b", 3));
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_file_bytes(dir + "/nope.bin"); }), "nope.bin",
                        "cannot open (No such file or directory)");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { write_file_bytes(dir, "x"); }), "mesh_file",
                        "cannot open for writing");
}

}  // namespace
}  // namespace unfurl
