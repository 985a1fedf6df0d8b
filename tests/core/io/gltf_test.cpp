#include "core/io/gltf.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/error.h"
#include "core/io/io_test_helpers.h"
#include "core/mesh/topology.h"
#include "core/mesh/validate.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

using nlohmann::json;
using test::expect_same_mesh;
using test::thrown_message;
using test::write_scratch;

constexpr double kFloatTol = 1e-6;  // float32 rounding of coordinates of size <= 4

template <class T>
std::string bytes_of(const std::vector<T>& v) {
  std::string s(v.size() * sizeof(T), '\0');
  if (!v.empty()) std::memcpy(s.data(), v.data(), s.size());
  return s;
}

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += {t[v >> 18], t[(v >> 12) & 63], i + 1 < in.size() ? t[(v >> 6) & 63] : '=', '='};
  }
  return out;
}

/// A hand-built glTF document: one buffer, views and accessors added in order.
struct Doc {
  json j = {{"asset", {{"version", "2.0"}}}, {"accessors", json::array()}, {"bufferViews", json::array()}};
  std::string bin;

  int view(const std::string& bytes, int stride = 0) {
    while (bin.size() % 4) bin += '\0';
    json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}};
    if (stride) v["byteStride"] = stride;
    bin += bytes;
    j["bufferViews"].push_back(v);
    return static_cast<int>(j["bufferViews"].size()) - 1;
  }
  int accessor(int view, int component_type, std::size_t count, const std::string& type, std::size_t offset = 0,
               bool normalized = false) {
    json a = {{"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}};
    if (offset) a["byteOffset"] = offset;
    if (normalized) a["normalized"] = true;
    j["accessors"].push_back(a);
    return static_cast<int>(j["accessors"].size()) - 1;
  }
  int floats(const std::vector<float>& v, const std::string& type, int per) {
    return accessor(view(bytes_of(v)), TINYGLTF_COMPONENT_TYPE_FLOAT, v.size() / per, type);
  }
  /// Single mesh with the given primitives, instantiated by one node of scene 0.
  void single_mesh(const json& primitives) {
    j["meshes"] = json::array({{{"primitives", primitives}}});
    j["nodes"] = json::array({{{"mesh", 0}}});
    j["scenes"] = json::array({{{"nodes", {0}}}});
    j["scene"] = 0;
  }
  std::string gltf() {
    json d = j;
    d["buffers"] =
        json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    return d.dump();
  }
  std::string glb() {
    json d = j;
    d["buffers"] = json::array({{{"byteLength", bin.size()}}});
    std::string js = d.dump();
    while (js.size() % 4) js += ' ';
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    std::string out;
    auto u32 = [&out](std::uint32_t x) { out.append(reinterpret_cast<const char*>(&x), 4); };
    u32(0x46546C67);
    u32(2);
    u32(static_cast<std::uint32_t>(12 + 8 + js.size() + 8 + b.size()));
    u32(static_cast<std::uint32_t>(js.size()));
    u32(0x4E4F534A);
    out += js;
    u32(static_cast<std::uint32_t>(b.size()));
    u32(0x004E4942);
    out += b;
    return out;
  }
};

const std::vector<float> kSquare = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};

/// Unit square primitive: POSITION + indices of the given component type.
Doc square_doc(int index_type) {
  Doc d;
  const int pos = d.floats(kSquare, "VEC3", 3);
  std::string idx;
  const std::vector<unsigned> tri = {0, 1, 2, 0, 2, 3};
  if (index_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
    idx = bytes_of(std::vector<std::uint8_t>(tri.begin(), tri.end()));
  if (index_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
    idx = bytes_of(std::vector<std::uint16_t>(tri.begin(), tri.end()));
  if (index_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    idx = bytes_of(std::vector<std::uint32_t>(tri.begin(), tri.end()));
  const int ind = d.accessor(d.view(idx), index_type, 6, "SCALAR");
  d.single_mesh(json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", ind}, {"mode", 4}}}));
  return d;
}

std::string gltf2_dir() {
  const std::string dir = test::assimp_models_dir();
  return dir.empty() ? dir : dir + "/glTF2";
}

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(Gltf, RoundTripGltfRebuildsWeldedTopologyAndSeamsExactly) {
  TriMesh m = test::cube_with_seams();
  m.V.row(6) << 0.1, 1.0 / 3.0, 0.75;
  const std::string path = test::scratch_dir("gltf") + "/cube.gltf";
  write_gltf(path, m);
  const TriMesh r = read_gltf(path);
  expect_same_mesh(r, m, kFloatTol);
  EXPECT_EQ(seam_edges(r), seam_edges(m));
  EXPECT_TRUE(validate(r).closed);
}

TEST(Gltf, RoundTripGlbRebuildsWeldedTopologyExactly) {
  const TriMesh m = test::cube_with_seams();
  const std::string path = test::scratch_dir("gltf") + "/cube.glb";
  write_gltf(path, m);
  const TriMesh r = read_gltf(path);
  expect_same_mesh(r, m, kFloatTol);
}

TEST(Gltf, RoundTripKeepsCoincidentVerticesUnreferencedRowsAndUvsWithoutUvs) {
  // Two squares sharing the positions of an edge but not its vertices (a cut), plus an isolated vertex.
  TriMesh m;
  m.V.resize(7, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 5, 5, 5;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 4, 3, 5;
  for (const std::string ext : {".gltf", ".glb"}) {
    const std::string path = test::scratch_dir("gltf") + "/cut" + ext;
    write_gltf(path, m);
    expect_same_mesh(read_gltf(path), m, kFloatTol);
  }
  TriMesh with_uv = test::unit_square();
  with_uv.UV.conservativeResize(6, 2);
  with_uv.UV.bottomRows(2) << 7, 8, 9, 10;  // unreferenced UVs
  with_uv.V.conservativeResize(5, 3);
  with_uv.V.row(4) << 3, 3, 3;  // unreferenced vertex
  const std::string path = test::scratch_dir("gltf") + "/extra_rows.glb";
  write_gltf(path, with_uv);
  expect_same_mesh(read_gltf(path), with_uv, kFloatTol);
}

TEST(Gltf, RoundTripOfALargeMeshUsesU32IndicesAndStaysExact) {
  const TriMesh m = test::grid_disc(260);  // 68121 glTF vertices: more than u16 can index
  const std::string path = test::scratch_dir("gltf") + "/grid.glb";
  write_gltf(path, m);
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
  EXPECT_EQ(model.accessors[static_cast<std::size_t>(model.meshes[0].primitives[0].indices)].componentType,
            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  expect_same_mesh(read_gltf(path), m, kFloatTol);
}

TEST(Gltf, WrittenFilesLoadInTinygltfWithoutErrorsOrWarnings) {
  const TriMesh m = test::cube_with_seams();
  for (const std::string ext : {".gltf", ".glb"}) {
    const std::string path = test::scratch_dir("gltf") + "/check" + ext;
    write_gltf(path, m);
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                  : loader.LoadASCIIFromFile(&model, &err, &warn, path);
    ASSERT_TRUE(ok) << err;
    EXPECT_EQ(err, "");
    EXPECT_EQ(warn, "");
    ASSERT_EQ(model.meshes.size(), 1u);
    const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
    EXPECT_EQ(prim.mode, TINYGLTF_MODE_TRIANGLES);
    const tinygltf::Accessor& pos = model.accessors[static_cast<std::size_t>(prim.attributes.at("POSITION"))];
    EXPECT_EQ(pos.minValues, (std::vector<double>{0, 0, 0}));
    EXPECT_EQ(pos.maxValues, (std::vector<double>{1, 1, 1}));
    for (const char* name : {"_UNFURL_VERTEX", "_UNFURL_UV"}) {
      ASSERT_EQ(prim.attributes.count(name), 1u) << name;
      const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(prim.attributes.at(name))];
      EXPECT_EQ(a.type, TINYGLTF_TYPE_SCALAR);
      EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);  // custom attributes may not be UNSIGNED_INT
    }
    const tinygltf::Accessor& idx = model.accessors[static_cast<std::size_t>(prim.indices)];
    EXPECT_EQ(idx.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    EXPECT_EQ(idx.count, 36u);
    EXPECT_EQ(pos.count, 14u);  // (vertex, UV) pairs of the cross net: one per UV point
    if (ext == ".gltf") {
      EXPECT_EQ(model.buffers[0].uri.rfind("data:application/octet-stream;base64,", 0), 0u);
    }
  }
}

TEST(Gltf, WrittenGltfAndGlbReadBackIdentically) {
  TriMesh m = test::cube_with_seams();
  m.V.row(3) << -0.3, 1.0 / 7.0, 2.5;
  m.UV.row(2) << 0.7, 1.0 / 3.0;
  const std::string dir = test::scratch_dir("gltf");
  write_gltf(dir + "/same.gltf", m);
  write_gltf(dir + "/same.GLB", m);  // extension in any case
  const TriMesh from_gltf = read_gltf(dir + "/same.gltf");
  const TriMesh from_glb = read_gltf(dir + "/same.GLB");
  expect_same_mesh(from_glb, from_gltf, 0.0);
  expect_same_mesh(from_gltf, m, kFloatTol);
  EXPECT_EQ(from_gltf.V(3, 1), static_cast<double>(static_cast<float>(1.0 / 7.0)));
  EXPECT_EQ(from_gltf.UV(2, 1), 1.0 - static_cast<double>(static_cast<float>(1.0 - 1.0 / 3.0)));

  // One scene, node, mesh and primitive; the .glb keeps its buffer in the BIN chunk, the .gltf in a data URI.
  for (const std::string name : {"same.gltf", "same.GLB"}) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    const bool glb = name == "same.GLB";
    ASSERT_TRUE(glb ? loader.LoadBinaryFromFile(&model, &err, &warn, dir + "/" + name)
                    : loader.LoadASCIIFromFile(&model, &err, &warn, dir + "/" + name))
        << err;
    EXPECT_EQ(model.defaultScene, 0) << name;
    ASSERT_EQ(model.scenes.size(), 1u) << name;
    EXPECT_EQ(model.scenes[0].nodes, std::vector<int>{0}) << name;
    ASSERT_EQ(model.nodes.size(), 1u) << name;
    EXPECT_EQ(model.nodes[0].mesh, 0) << name;
    ASSERT_EQ(model.meshes.size(), 1u) << name;
    EXPECT_EQ(model.meshes[0].primitives.size(), 1u) << name;
    EXPECT_TRUE(model.materials.empty()) << name;
    ASSERT_EQ(model.buffers.size(), 1u) << name;
    EXPECT_EQ(model.buffers[0].uri.empty(), glb) << name;
    EXPECT_EQ(model.buffers[0].data.size() % 4, 0u) << name;
    for (const tinygltf::BufferView& view : model.bufferViews) {
      EXPECT_EQ(view.byteOffset % 4, 0u) << name;
      EXPECT_EQ(view.byteStride, 0u) << name;
    }
    EXPECT_EQ(model.asset.version, "2.0");
    EXPECT_EQ(model.asset.generator, "unfurl");
  }
}

TEST(Gltf, WriteFailuresAreIoErrorsNamingTheFile) {
  const std::string dir = test::scratch_dir("gltf");
  for (const std::string name : {"x.gltf", "x.glb"}) {
    const std::string path = dir + "/missing/dir/" + name;
    EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { write_gltf(path, test::unit_square()); }), path,
                          "cannot open for writing");
  }
  // A directory in the file's place.
  std::filesystem::create_directories(dir + "/taken.glb");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { write_gltf(dir + "/taken.glb", test::unit_square()); }),
                        "taken.glb", "cannot open for writing");
}

TEST(Gltf, WriteRejectsMeshesGltfCannotHold) {
  const std::string dir = test::scratch_dir("gltf");
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { write_gltf(dir + "/empty.glb", TriMesh{}); }), "empty.glb",
                        "without faces");
  TriMesh m = test::unit_square();
  m.FUV(0, 0) = 11;
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { write_gltf(dir + "/bad.gltf", m); }), "bad.gltf",
                        "UV index 11 out of range");
  m = test::unit_square();
  m.V(0, 0) = 1e300;
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { write_gltf(dir + "/huge.gltf", m); }), "huge.gltf",
                        "exceeds the float range");
  EXPECT_THROW(write_gltf(dir + "/missing/dir/x.glb", test::unit_square()), IoError);
}

// ---------------------------------------------------------------------------------------------
// Reading hand-built files

TEST(Gltf, ReadsIndicesOfEveryComponentTypeAlike) {
  for (const int type : {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}) {
    Doc d = square_doc(type);
    const TriMesh m = read_gltf(write_scratch("gltf", "square_" + std::to_string(type) + ".gltf", d.gltf()));
    ASSERT_EQ(m.num_faces(), 2) << type;
    EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
    EXPECT_EQ(m.V(2, 0), 1.0);
    EXPECT_FALSE(m.has_uv());
    const TriMesh b = read_gltf(write_scratch("gltf", "square_" + std::to_string(type) + ".glb", d.glb()));
    expect_same_mesh(b, m, 0.0);
  }
}

TEST(Gltf, NonIndexedTrianglesAreWeldedByPositionUnlessDisabled) {
  Doc d;
  const int pos = d.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", 3);
  d.single_mesh(json::array({{{"attributes", {{"POSITION", pos}}}}}));  // mode defaults to TRIANGLES
  const std::string path = write_scratch("gltf", "soup.gltf", d.gltf());
  const TriMesh welded = read_gltf(path);
  EXPECT_EQ(welded.num_vertices(), 4);
  EXPECT_EQ(welded.F.row(1), Eigen::RowVector3i(0, 2, 3));
  GltfReadOptions opts;
  opts.weld_by_position = false;
  const TriMesh soup = read_gltf(path, opts);
  EXPECT_EQ(soup.num_vertices(), 6);
  EXPECT_EQ(soup.F.row(1), Eigen::RowVector3i(3, 4, 5));
}

TEST(Gltf, ReadsTriangleStripsAndFansWithGltfWinding) {
  Doc d;
  const int pos = d.floats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 2, 0}, "VEC3", 3);
  d.single_mesh(json::array({{{"attributes", {{"POSITION", pos}}}, {"mode", 5}}}));
  const TriMesh strip = read_gltf(write_scratch("gltf", "strip.gltf", d.gltf()));
  ASSERT_EQ(strip.num_faces(), 3);
  EXPECT_EQ(strip.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(strip.F.row(1), Eigen::RowVector3i(1, 3, 2));  // odd triangle i: {v_i, v_i+2, v_i+1}
  EXPECT_EQ(strip.F.row(2), Eigen::RowVector3i(2, 3, 4));
  EXPECT_TRUE(validate(strip).orientation_conflicts.empty());

  Doc f;
  const int fpos = f.floats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3", 3);
  f.single_mesh(json::array({{{"attributes", {{"POSITION", fpos}}}, {"mode", 6}}}));
  const TriMesh fan = read_gltf(write_scratch("gltf", "fan.gltf", f.gltf()));
  ASSERT_EQ(fan.num_faces(), 2);
  EXPECT_EQ(fan.F.row(0), Eigen::RowVector3i(1, 2, 0));
  EXPECT_EQ(fan.F.row(1), Eigen::RowVector3i(2, 3, 0));
}

TEST(Gltf, HonoursByteStrideOfInterleavedAttributes) {
  Doc d;
  // Interleaved x y z u v per vertex: stride 20 bytes.
  std::vector<float> inter;
  const std::vector<float> uv = {0, 0, 1, 0, 1, 1, 0, 1};
  for (int i = 0; i < 4; ++i)
    inter.insert(inter.end(), {kSquare[3 * i], kSquare[3 * i + 1], kSquare[3 * i + 2], uv[2 * i], uv[2 * i + 1]});
  const int v = d.view(bytes_of(inter), 20);
  const int pos = d.accessor(v, TINYGLTF_COMPONENT_TYPE_FLOAT, 4, "VEC3");
  const int tex = d.accessor(v, TINYGLTF_COMPONENT_TYPE_FLOAT, 4, "VEC2", 12);
  const int ind = d.accessor(d.view(bytes_of(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3})),
                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, 6, "SCALAR");
  d.single_mesh(json::array({{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", tex}}}, {"indices", ind}}}));
  const TriMesh m = read_gltf(write_scratch("gltf", "interleaved.gltf", d.gltf()));
  ASSERT_EQ(m.num_vertices(), 4);
  ASSERT_TRUE(m.has_uv());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(m.V(i, 0), kSquare[3 * i]);
    EXPECT_EQ(m.V(i, 1), kSquare[3 * i + 1]);
    EXPECT_EQ(m.UV(m.FUV(i == 3 ? 1 : 0, i == 3 ? 2 : i), 0), uv[2 * i]);
  }
  // v is flipped: glTF (0,0) is the top-left corner.
  EXPECT_EQ(m.UV(m.FUV(0, 0), 1), 1.0);
  EXPECT_EQ(m.UV(m.FUV(0, 2), 1), 0.0);
}

TEST(Gltf, ReadsNormalizedIntegerTexcoords) {
  for (const int type : {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}) {
    Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    // (u, v_gltf) per vertex: (0,1) (1,1) (1,0) (0,0), i.e. TriMesh (u, v) = (0,0) (1,0) (1,1) (0,1).
    const std::string bytes = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE
                                  ? bytes_of(std::vector<std::uint8_t>{0, 255, 255, 255, 255, 0, 0, 0})
                                  : bytes_of(std::vector<std::uint16_t>{0, 65535, 65535, 65535, 65535, 0, 0, 0});
    const int tex = d.accessor(d.view(bytes), type, 4, "VEC2", 0, true);
    d.j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = tex;
    const TriMesh m = read_gltf(write_scratch("gltf", "normalized_" + std::to_string(type) + ".gltf", d.gltf()));
    ASSERT_TRUE(m.has_uv());
    EXPECT_EQ(m.UV.row(m.FUV(0, 0)), Eigen::RowVector2d(0, 0)) << type;
    EXPECT_EQ(m.UV.row(m.FUV(0, 1)), Eigen::RowVector2d(1, 0)) << type;
    EXPECT_EQ(m.UV.row(m.FUV(0, 2)), Eigen::RowVector2d(1, 1)) << type;
    EXPECT_EQ(m.UV.row(m.FUV(1, 2)), Eigen::RowVector2d(0, 1)) << type;
    d.j["accessors"][static_cast<std::size_t>(tex)]["normalized"] = false;  // integer UVs must be normalized
    EXPECT_ONE_LINE_ERROR(
        thrown_message<InvalidInput>([&] { read_gltf(write_scratch("gltf", "unnormalized.gltf", d.gltf())); }),
        "unnormalized.gltf", "TEXCOORD_0 must be VEC2 of FLOAT or normalized");
  }
}

TEST(Gltf, AppliesNodeTransformsAndKeepsMirroredInstancesCounterClockwise) {
  Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  d.j["nodes"] = json::array({{{"translation", {10, 0, 0}}, {"children", {1}}}, {{"mesh", 0}, {"scale", {2, 2, 2}}}});
  const TriMesh m = read_gltf(write_scratch("gltf", "transform.gltf", d.gltf()));
  EXPECT_EQ(m.V.row(2), Eigen::RowVector3d(12, 2, 0));

  d.j["nodes"] = json::array({{{"mesh", 0}, {"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}});
  const TriMesh mirrored = read_gltf(write_scratch("gltf", "mirrored.gltf", d.gltf()));
  EXPECT_EQ(mirrored.V.row(1), Eigen::RowVector3d(-1, 0, 0));
  EXPECT_EQ(mirrored.F.row(0), Eigen::RowVector3i(0, 2, 1));  // swapped to stay counter-clockwise
  const Eigen::RowVector3d n = (mirrored.V.row(mirrored.F(0, 1)) - mirrored.V.row(mirrored.F(0, 0)))
                                   .cross(mirrored.V.row(mirrored.F(0, 2)) - mirrored.V.row(mirrored.F(0, 0)));
  EXPECT_GT(n.z(), 0);

  d.j["nodes"] = json::array({{{"mesh", 0}, {"rotation", {0, 0, std::sqrt(0.5), std::sqrt(0.5)}}}});  // 90 deg about z
  const TriMesh rotated = read_gltf(write_scratch("gltf", "rotated.gltf", d.gltf()));
  EXPECT_NEAR(rotated.V(1, 0), 0.0, 1e-12);
  EXPECT_NEAR(rotated.V(1, 1), 1.0, 1e-12);
}

TEST(Gltf, MergesPrimitivesByDefaultOrReadsTheSelectedOne) {
  Doc d;
  const int a = d.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", 3);
  const int b = d.floats({5, 0, 0, 6, 0, 0, 5, 1, 0, 6, 1, 0}, "VEC3", 3);
  const int ib = d.accessor(d.view(bytes_of(std::vector<std::uint8_t>{0, 1, 2, 2, 1, 3})),
                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, 6, "SCALAR");
  d.single_mesh(
      json::array({{{"attributes", {{"POSITION", a}}}}, {{"attributes", {{"POSITION", b}}}, {"indices", ib}}}));
  d.j["nodes"].push_back({{"mesh", 0}, {"translation", {0, 0, 7}}});
  d.j["scenes"][0]["nodes"] = {0, 1};
  const std::string path = write_scratch("gltf", "multi.glb", d.glb());
  const TriMesh all = read_gltf(path);
  EXPECT_EQ(all.num_faces(), 2 * (1 + 2));  // two instances of a 2-primitive mesh
  EXPECT_EQ(all.num_vertices(), 2 * (3 + 4));
  EXPECT_EQ(all.V.col(2).maxCoeff(), 7.0);
  GltfReadOptions one;
  one.primitive = 1;
  const TriMesh second = read_gltf(path, one);
  EXPECT_EQ(second.num_faces(), 2);
  EXPECT_EQ(second.V(0, 0), 5.0);
  one.primitive = 3;
  EXPECT_EQ(read_gltf(path, one).V(0, 2), 7.0);
  one.primitive = 4;
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_gltf(path, one); }), "multi.glb",
                        "primitive 4 requested but the file has 4 primitive instances");
  one.primitive = -2;
  EXPECT_THROW(read_gltf(path, one), InvalidInput);
}

TEST(Gltf, ReadsSparseAccessors) {
  Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const int si = d.view(bytes_of(std::vector<std::uint16_t>{2, 0}));
  const int sv = d.view(bytes_of(std::vector<float>{3, 3, 3}));
  d.j["accessors"][0]["sparse"] = {
      {"count", 1}, {"indices", {{"bufferView", si}, {"componentType", 5123}}}, {"values", {{"bufferView", sv}}}};
  const TriMesh m = read_gltf(write_scratch("gltf", "sparse.gltf", d.gltf()));
  EXPECT_EQ(m.V.row(2), Eigen::RowVector3d(3, 3, 3));
  EXPECT_EQ(m.V.row(1), Eigen::RowVector3d(1, 0, 0));
}

TEST(Gltf, WithoutASceneEveryMeshIsRead) {
  Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  d.j.erase("scenes");
  d.j.erase("scene");
  d.j.erase("nodes");
  EXPECT_EQ(read_gltf(write_scratch("gltf", "noscene.gltf", d.gltf())).num_faces(), 2);
}

// ---------------------------------------------------------------------------------------------
// Bad input: every failure is one line naming the file.

TEST(Gltf, RejectsNonTrianglePrimitives) {
  for (const int mode : {0, 1, 2, 3}) {
    Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    d.j["meshes"][0]["primitives"][0]["mode"] = mode;
    const std::string path = write_scratch("gltf", "lines.gltf", d.gltf());
    EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_gltf(path); }), "lines.gltf",
                          "mesh 0 primitive 0: non-triangle primitive (mode " + std::to_string(mode));
  }
}

TEST(Gltf, RejectsIndicesOutOfRangeAndNonFinitePositions) {
  Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE);
  d.bin[kSquare.size() * 4 + 5] = 9;  // last index -> 9
  const std::string path = write_scratch("gltf", "index.gltf", d.gltf());
  EXPECT_EQ(thrown_message<InvalidInput>([&] { read_gltf(path); }),
            path + ": mesh 0 primitive 0: index 9 out of range (4 vertices)");

  Doc n = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(n.bin.data() + 4 * 4, &nan, 4);  // vertex 1, y
  const std::string npath = write_scratch("gltf", "nan.glb", n.glb());
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_gltf(npath); }), "nan.glb",
                        "vertex 1 has a non-finite coordinate (NaN)");
}

TEST(Gltf, RejectsAccessorsOutsideTheirBufferBeforeReading) {
  Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  d.j["accessors"][0]["count"] = 5;  // 60 bytes from a 48-byte view
  const std::string p1 = write_scratch("gltf", "count.gltf", d.gltf());
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(p1); }), "count.gltf", "truncated buffer");

  Doc e = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  e.j["bufferViews"][0]["byteLength"] = 4000;
  const std::string p2 = write_scratch("gltf", "view.glb", e.glb());
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(p2); }), "view.glb", "exceeds buffer 0");

  Doc f = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  f.j["accessors"][0]["count"] = 4000000000ull;
  const std::string p3 = write_scratch("gltf", "hugecount.gltf", f.gltf());
  EXPECT_THROW(read_gltf(p3), InvalidInput);

  Doc g = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  g.j["accessors"][0]["byteOffset"] = 40;
  const std::string p4 = write_scratch("gltf", "offset.gltf", g.gltf());
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(p4); }), "offset.gltf", "truncated buffer");

  Doc h = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  h.j["bufferViews"][0]["byteStride"] = 4;
  const std::string p5 = write_scratch("gltf", "stride.gltf", h.gltf());
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_gltf(p5); }), "stride.gltf",
                        "byteStride 4 is smaller than an element");

  Doc s = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  s.j["accessors"][0]["sparse"] = {{"count", 1},
                                   {"indices", {{"bufferView", 1}, {"componentType", 5123}, {"byteOffset", 400}}},
                                   {"values", {{"bufferView", 0}}}};
  const std::string p6 = write_scratch("gltf", "sparse_bad.gltf", s.gltf());
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(p6); }), "sparse_bad.gltf", "truncated buffer");
}

TEST(Gltf, RejectsUnsupportedAccessorTypes) {
  Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  d.j["accessors"][1]["componentType"] = TINYGLTF_COMPONENT_TYPE_FLOAT;  // float indices
  d.j["accessors"][1]["count"] = 3;
  EXPECT_ONE_LINE_ERROR(
      thrown_message<InvalidInput>([&] { read_gltf(write_scratch("gltf", "findex.gltf", d.gltf())); }), "findex.gltf",
      "indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  Doc p = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  p.j["accessors"][0]["type"] = "VEC2";
  p.j["accessors"][0]["count"] = 6;
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_gltf(write_scratch("gltf", "pos2.gltf", p.gltf())); }),
                        "pos2.gltf", "POSITION must be FLOAT VEC3");
  Doc t = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const int tex = t.floats({0, 0, 1, 0, 1, 1}, "VEC2", 2);  // 3 UVs for 4 positions
  t.j["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = tex;
  EXPECT_ONE_LINE_ERROR(
      thrown_message<InvalidInput>([&] { read_gltf(write_scratch("gltf", "uvcount.gltf", t.gltf())); }), "uvcount.gltf",
      "TEXCOORD_0 has 3 elements but POSITION has 4");
  Doc np = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  np.j["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 0}};
  EXPECT_ONE_LINE_ERROR(
      thrown_message<InvalidInput>([&] { read_gltf(write_scratch("gltf", "nopos.gltf", np.gltf())); }), "nopos.gltf",
      "has no POSITION attribute");
}

TEST(Gltf, RejectsBrokenContainersAndJson) {
  const std::string dir = test::scratch_dir("gltf");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(dir + "/missing.glb"); }), "missing.glb",
                        "cannot open");
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(write_scratch("gltf", "empty.gltf", "")); }),
                        "empty.gltf", "empty file");
  EXPECT_EQ(thrown_message<IoError>([&] { read_gltf(write_scratch("gltf", "mesh.glb", "{\"asset\":{}}")); }),
            dir + "/mesh.glb: not a glTF binary (bad magic)");
  EXPECT_ONE_LINE_ERROR(
      thrown_message<IoError>([&] { read_gltf(write_scratch("gltf", "json.gltf", "{\"asset\": {\"version\": ")); }),
      "json.gltf", "cannot load glTF");
  EXPECT_ONE_LINE_ERROR(
      thrown_message<IoError>([&] { read_gltf(write_scratch("gltf", "garbage.gltf", "\x01\x02garbage")); }),
      "garbage.gltf", "cannot load glTF");

  const std::string glb = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT).glb();
  EXPECT_ONE_LINE_ERROR(
      thrown_message<IoError>([&] { read_gltf(write_scratch("gltf", "cut3.glb", glb.substr(0, 3))); }), "cut3.glb",
      "not a glTF binary (bad magic)");
  for (const std::size_t cut : {std::size_t{11}, std::size_t{19}, std::size_t{40}, glb.size() - 30, glb.size() - 1}) {
    const std::string path = write_scratch("gltf", "cut.glb", glb.substr(0, cut));
    SCOPED_TRACE(cut);
    EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(path); }), "cut.glb", "truncated");
  }
  std::string v1 = glb;
  v1[4] = 1;
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(write_scratch("gltf", "v1.glb", v1)); }), "v1.glb",
                        "unsupported glTF binary version 1");
  std::string chunk = glb;
  const std::uint32_t big = 1u << 30;
  std::memcpy(chunk.data() + 12, &big, 4);  // JSON chunk longer than the file
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(write_scratch("gltf", "chunk.glb", chunk)); }),
                        "chunk.glb", "truncated glTF binary (JSON chunk");
  // BIN chunk length overrunning the file by less than its 8-byte header (tinygltf's own check misses this).
  std::string bin = glb;
  std::uint32_t json_len = 0;
  std::memcpy(&json_len, bin.data() + 12, 4);
  std::uint32_t bin_len = 0;
  std::memcpy(&bin_len, bin.data() + 20 + json_len, 4);
  bin_len += 4;
  std::memcpy(bin.data() + 20 + json_len, &bin_len, 4);
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(write_scratch("gltf", "binlen.glb", bin)); }),
                        "binlen.glb", "truncated glTF binary (BIN chunk");
}

TEST(Gltf, MissingExternalBufferIsAnIoErrorNamingBothFiles) {
  Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  json j = d.j;
  j["buffers"] = json::array({{{"byteLength", d.bin.size()}, {"uri", "absent_buffer.bin"}}});
  std::filesystem::remove(test::scratch_dir("gltf") + "/absent_buffer.bin");
  const std::string path = write_scratch("gltf", "external.gltf", j.dump());
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(path); }), "external.gltf", "absent_buffer.bin");
  write_scratch("gltf", "absent_buffer.bin", d.bin.substr(0, 10));  // present but short
  EXPECT_ONE_LINE_ERROR(thrown_message<IoError>([&] { read_gltf(path); }), "external.gltf", "cannot load glTF");
  write_scratch("gltf", "absent_buffer.bin", d.bin);
  EXPECT_EQ(read_gltf(path).num_faces(), 2);
}

TEST(Gltf, RejectsNodeCyclesAndBadReferences) {
  Doc d = square_doc(TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  d.j["nodes"] = json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}});
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_gltf(write_scratch("gltf", "cycle.gltf", d.gltf())); }),
                        "cycle.gltf", "node hierarchy has a cycle through node 0");
  d.j["nodes"] = json::array({{{"mesh", 0}, {"children", {7}}}});
  EXPECT_ONE_LINE_ERROR(thrown_message<InvalidInput>([&] { read_gltf(write_scratch("gltf", "child.gltf", d.gltf())); }),
                        "child.gltf", "node 0 refers to node 7, which does not exist");
  d.j["nodes"] = json::array({{{"mesh", 3}}});
  EXPECT_ONE_LINE_ERROR(
      thrown_message<InvalidInput>([&] { read_gltf(write_scratch("gltf", "meshref.gltf", d.gltf())); }), "meshref.gltf",
      "refers to mesh 3");
  d.j["nodes"] = json::array({{{"mesh", 0}, {"matrix", {1, 2, 3}}}});
  EXPECT_THROW(read_gltf(write_scratch("gltf", "matrix.gltf", d.gltf())), std::exception);
}

// ---------------------------------------------------------------------------------------------
// Real files from assimp-testmodels

TEST(Gltf, ReadsBoxTexturedAsAClosedCubeInEveryPackaging) {
  const std::string dir = gltf2_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  const TriMesh m = read_gltf(dir + "/BoxTextured-glTF/BoxTextured.gltf");
  EXPECT_EQ(m.num_vertices(), 8);
  EXPECT_EQ(m.num_faces(), 12);
  ASSERT_TRUE(m.has_uv());
  const ValidationReport r = validate(m);
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.closed);
  ASSERT_TRUE(r.genus.has_value());
  EXPECT_EQ(*r.genus, 0);
  EXPECT_TRUE(r.orientation_conflicts.empty());
  EXPECT_EQ(m.V.col(1).maxCoeff(), 0.5);
  expect_same_mesh(read_gltf(dir + "/BoxTextured-glTF-Binary/BoxTextured.glb"), m, 0.0);
  expect_same_mesh(read_gltf(dir + "/BoxTextured-glTF-Embedded/BoxTextured.gltf"), m, 0.0);
  GltfReadOptions split;
  split.weld_by_position = false;
  EXPECT_EQ(read_gltf(dir + "/BoxTextured-glTF/BoxTextured.gltf", split).num_vertices(), 24);
}

TEST(Gltf, AssimpBrokenFilesGiveOneLineErrorsNamingTheFile) {
  const std::string dir = gltf2_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  struct Case {
    std::string file;
    bool io;  // IoError (file problem) or InvalidInput (bad content)
    std::string reason;
  };
  const std::vector<Case> cases = {
      {"IndexOutOfRange/IndexOutOfRange.gltf", false, "index 255 out of range (24 vertices)"},
      {"IndexOutOfRange/AllIndicesOutOfRange.gltf", false, "index 65535 out of range (24 vertices)"},
      {"MissingBin/BoxTextured.gltf", true, "BoxTextured0.bin"},
      {"SchemaFailures/sceneWrongType.gltf", true, "cannot load glTF"},
      {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", false, "vertex 0 has a non-finite coordinate (-Inf)"},
      {"wrongTypes/badArray.gltf", false, "no triangle primitives"},
      {"IncorrectVertexArrays/Cube.gltf", false,
       "mesh 1 primitive 0: 35 vertices for TRIANGLES is not a multiple of 3"},
      {"RecursiveNodes/RecursiveNodes.gltf", false, "node hierarchy has a cycle through node 0"},
      {"TestNoRootNode/NoScene.gltf", false, "no triangle primitives"},
      {"TestNoRootNode/SceneWithoutNodes.gltf", false, "no triangle primitives"},
  };
  for (const Case& c : cases) {
    const std::string path = dir + "/" + c.file;
    const std::string msg = c.io ? thrown_message<IoError>([&] { read_gltf(path); })
                                 : thrown_message<InvalidInput>([&] { read_gltf(path); });
    EXPECT_ONE_LINE_ERROR(msg, path, c.reason);
  }
}

TEST(Gltf, AssimpFilesWithFaultsOutsideTheGeometryStillLoad) {
  const std::string dir = gltf2_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  // Wrong types in materials, textures and names: the geometry is a valid textured box.
  for (const char* file :
       {"wrongTypes/badExtension.gltf", "wrongTypes/badNumber.gltf", "wrongTypes/badObject.gltf",
        "wrongTypes/badString.gltf", "wrongTypes/badUint.gltf", "BoxBadNormals-glTF-Binary/BoxBadNormals.glb"}) {
    const TriMesh m = read_gltf(dir + "/" + file);
    EXPECT_EQ(m.num_vertices(), 8) << file;
    EXPECT_EQ(m.num_faces(), 12) << file;
  }
  // The valid first primitive of IncorrectVertexArrays, selected on its own.
  GltfReadOptions first;
  first.primitive = 0;
  const TriMesh cube = read_gltf(dir + "/IncorrectVertexArrays/Cube.gltf", first);
  EXPECT_EQ(cube.num_faces(), 12);
  EXPECT_EQ(cube.num_vertices(), 8);
  // TEXCOORD_0 missing on some primitives: UVs are dropped, geometry kept.
  const TriMesh planes = read_gltf(dir + "/issue_3269/texcoord_crash.gltf");
  EXPECT_EQ(planes.num_faces(), 10);
  EXPECT_FALSE(planes.has_uv());
}

TEST(Gltf, EveryAssimpGltfLoadsOrFailsWithAOneLineErrorNamingIt) {
  const std::string dir = gltf2_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  int loaded = 0, failed = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    const std::string path = entry.path().string();
    try {
      const TriMesh m = read_gltf(path);
      EXPECT_TRUE(validate(m).ok()) << path;
      ++loaded;
    } catch (const IoError& e) {
      EXPECT_ONE_LINE_ERROR(e.what(), path, ": ");
      ++failed;
    } catch (const InvalidInput& e) {
      EXPECT_ONE_LINE_ERROR(e.what(), path, ": ");
      ++failed;
    }
  }
  EXPECT_GE(loaded, 20);
  EXPECT_GE(failed, 10);
}

}  // namespace
}  // namespace unfurl
