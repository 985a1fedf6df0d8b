#include "core/io/gltf_flattening.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/flatten/charts/chart_name.h"
#include "core/flatten/registry.h"
#include "core/io/gltf.h"
#include "core/surface/builtin_surfaces.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

GltfExportOptions options(GltfLayout layout, double tile_mm) {
  GltfExportOptions o;
  o.layout = layout;
  o.tile_mm = tile_mm;
  return o;
}

Flattening cone_geodesic() { return flatten_grid(sample_grid(*make_builtin_surface("cone"), 25, 17), "geodesic"); }

/// The icosphere (closed) in several lscm pieces.
Flattening sphere_pieces() { return flatten_mesh(test::icosphere(2), "lscm"); }

tinygltf::Model parse(const std::string& bytes, bool binary) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader([](tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                           void*) { return true; },
                        nullptr);
  tinygltf::Model m;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                       static_cast<unsigned>(bytes.size()))
                         : loader.LoadASCIIFromString(&m, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), "");
  EXPECT_TRUE(ok) << err;
  return m;
}

/// Every corner of `got` has the position and UV of the same corner of `want`, within `tol` (mm).
void expect_same_corners(const TriMesh& got, const TriMesh& want, double tol) {
  ASSERT_EQ(got.num_faces(), want.num_faces());
  ASSERT_EQ(got.F, want.F);  // the same faces on the same (source-numbered) vertices
  ASSERT_TRUE(got.has_uv());
  double dv = 0, duv = 0;
  for (int f = 0; f < want.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      dv = std::max(dv, (got.V.row(got.F(f, k)) - want.V.row(want.F(f, k))).norm());
      duv = std::max(duv, (got.UV.row(got.FUV(f, k)) - want.UV.row(want.FUV(f, k))).norm());
    }
  EXPECT_LT(dv, tol);
  EXPECT_LT(duv, tol);
}

TEST(GltfFlattening, RoundTripsVerticesInMillimetresFacesAndUvs) {
  for (const bool binary : {true, false}) {
    for (const Flattening& f : {cone_geodesic(), sphere_pieces()}) {
      const std::string bytes = gltf_flattening_bytes(f, binary, "x", options(GltfLayout::both, 7));
      TriMesh back = read_gltf_bytes(bytes, binary ? "x.glb" : "x.gltf");
      back.V *= 1000;  // metres in the file
      const TriMesh want = assembled_mesh(f);
      // float32 of metres: relative 6e-8 of coordinates below 200 mm; UVs (tiles of 7 mm) likewise.
      expect_same_corners(back, want, 1e-4);
    }
  }
}

TEST(GltfFlattening, PositionsInMetresTexcoord0InTilesTexcoord1InUnitSquare) {
  const Flattening f = cone_geodesic();
  const TriMesh mesh = assembled_mesh(f);
  const double tile = 12.5;
  const tinygltf::Model m = parse(gltf_flattening_bytes(f, true, "x", options(GltfLayout::surface, tile)), true);
  ASSERT_EQ(m.meshes.size(), 1u);
  const tinygltf::Primitive& p = m.meshes[0].primitives[0];
  const tinygltf::Accessor& pos = m.accessors[static_cast<std::size_t>(p.attributes.at("POSITION"))];
  const Eigen::Vector3d hi = mesh.V.colwise().maxCoeff(), lo = mesh.V.colwise().minCoeff();
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(pos.maxValues[static_cast<std::size_t>(c)], hi[c] / 1000, 1e-6);
    EXPECT_NEAR(pos.minValues[static_cast<std::size_t>(c)], lo[c] / 1000, 1e-6);
  }
  // TEXCOORD_0 spans the layout's extent in tiles; TEXCOORD_1 fills [0,1] along the larger side.
  auto read_vec2 = [&](const std::string& name) {
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(p.attributes.at(name))];
    const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const float* x = reinterpret_cast<const float*>(m.buffers[0].data.data() + v.byteOffset + a.byteOffset);
    Eigen::MatrixX2d out(static_cast<Eigen::Index>(a.count), 2);
    for (std::size_t i = 0; i < a.count; ++i) out.row(static_cast<Eigen::Index>(i)) << x[2 * i], x[2 * i + 1];
    return out;
  };
  const Eigen::MatrixX2d t0 = read_vec2("TEXCOORD_0"), t1 = read_vec2("TEXCOORD_1");
  const Eigen::Vector2d uv_extent = mesh.UV.colwise().maxCoeff() - mesh.UV.colwise().minCoeff();
  const Eigen::Vector2d t0_extent = t0.colwise().maxCoeff() - t0.colwise().minCoeff();
  EXPECT_NEAR(t0_extent.x(), uv_extent.x() / tile, 1e-4);
  EXPECT_NEAR(t0_extent.y(), uv_extent.y() / tile, 1e-4);
  EXPECT_NEAR(t1.minCoeff(), 0.0, 1e-6);
  EXPECT_NEAR(t1.maxCoeff(), 1.0, 1e-6);
  EXPECT_NEAR((t1.colwise().maxCoeff() - t1.colwise().minCoeff()).maxCoeff(), 1.0, 1e-6);
  // The material: the tile image through TEXCOORD_0, repeating; unit normals.
  ASSERT_EQ(m.materials.size(), 1u);
  const int tex = m.materials[0].pbrMetallicRoughness.baseColorTexture.index;
  EXPECT_EQ(m.materials[0].pbrMetallicRoughness.baseColorTexture.texCoord, 0);
  const tinygltf::Sampler& s = m.samplers[static_cast<std::size_t>(m.textures[static_cast<std::size_t>(tex)].sampler)];
  EXPECT_EQ(s.wrapS, TINYGLTF_TEXTURE_WRAP_REPEAT);
  EXPECT_EQ(s.wrapT, TINYGLTF_TEXTURE_WRAP_REPEAT);
  EXPECT_EQ(m.images[static_cast<std::size_t>(m.textures[static_cast<std::size_t>(tex)].source)].mimeType, "image/png");
  EXPECT_EQ(p.attributes.count("NORMAL"), 1u);
}

TEST(GltfFlattening, OneNodeAndMeshPerPieceNamedAsThePatternAndTwoScenesForBoth) {
  const Flattening f = sphere_pieces();
  ASSERT_GT(f.charts.size(), 1u);
  const tinygltf::Model m = parse(gltf_flattening_bytes(f, false, "x", options(GltfLayout::both, 20)), false);
  ASSERT_EQ(m.scenes.size(), 2u);
  EXPECT_EQ(m.scenes[0].name, "surface");
  EXPECT_EQ(m.scenes[1].name, "pattern");
  EXPECT_EQ(m.defaultScene, 0);
  for (int s = 0; s < 2; ++s) {
    ASSERT_EQ(m.scenes[static_cast<std::size_t>(s)].nodes.size(), f.charts.size());
    for (std::size_t k = 0; k < f.charts.size(); ++k) {
      const tinygltf::Node& n = m.nodes[static_cast<std::size_t>(m.scenes[static_cast<std::size_t>(s)].nodes[k])];
      EXPECT_EQ(n.name, chart_name(f.charts[k], k));
      EXPECT_EQ(m.meshes[static_cast<std::size_t>(n.mesh)].name, chart_name(f.charts[k], k));
    }
  }
  // The pattern scene lies in z = 0 with the layout's flat coordinates in metres.
  const tinygltf::Node& flat = m.nodes[static_cast<std::size_t>(m.scenes[1].nodes[0])];
  const tinygltf::Accessor& pos =
      m.accessors[static_cast<std::size_t>(m.meshes[static_cast<std::size_t>(flat.mesh)].primitives[0].attributes.at("POSITION"))];
  EXPECT_EQ(pos.minValues[2], 0.0);
  EXPECT_EQ(pos.maxValues[2], 0.0);
  const MatrixX2d placed = f.charts[0].placement.apply(f.charts[0].mesh.UV);
  EXPECT_NEAR(pos.maxValues[0], placed.col(0).maxCoeff() / 1000, 1e-7);
}

// A chart placed mirrored (ChartPlacement::mirror, --mirror-pieces): the pattern scene holds its mirror
// image with its triangles listed counter-clockwise again (front faces towards +z, as its normals),
// the surface scene is as without the mirror, and TEXCOORD_0 is the mirror image of the unmirrored one.
TEST(GltfFlattening, AMirroredPieceLiesMirroredInThePatternSceneFacingUp) {
  Flattening plain = cone_geodesic();
  ASSERT_EQ(plain.charts.size(), 1u);
  plain.charts[0].placement = {};
  Flattening f = plain;
  ASSERT_EQ(f.charts.size(), 1u);
  f.charts[0].placement = {Eigen::Vector2d(500, 0), 0.0, true};
  const tinygltf::Model m = parse(gltf_flattening_bytes(f, true, "x", options(GltfLayout::both, 10)), true);
  const tinygltf::Model q = parse(gltf_flattening_bytes(plain, true, "x", options(GltfLayout::both, 10)), true);
  auto floats = [](const tinygltf::Model& g, int acc, int width) {
    const tinygltf::Accessor& a = g.accessors[static_cast<std::size_t>(acc)];
    const tinygltf::BufferView& v = g.bufferViews[static_cast<std::size_t>(a.bufferView)];
    const float* x = reinterpret_cast<const float*>(g.buffers[0].data.data() + v.byteOffset + a.byteOffset);
    Eigen::MatrixXd out(static_cast<Eigen::Index>(a.count), width);
    for (std::size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < width; ++c) out(static_cast<Eigen::Index>(i), c) = x[static_cast<std::size_t>(width) * i + static_cast<std::size_t>(c)];
    return out;
  };
  auto indices = [](const tinygltf::Model& g, int acc) {
    const tinygltf::Accessor& a = g.accessors[static_cast<std::size_t>(acc)];
    const tinygltf::BufferView& v = g.bufferViews[static_cast<std::size_t>(a.bufferView)];
    EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    const std::uint16_t* x = reinterpret_cast<const std::uint16_t*>(g.buffers[0].data.data() + v.byteOffset + a.byteOffset);
    return std::vector<int>(x, x + a.count);
  };
  auto prim = [](const tinygltf::Model& g, int scene) -> const tinygltf::Primitive& {
    const tinygltf::Node& n = g.nodes[static_cast<std::size_t>(g.scenes[static_cast<std::size_t>(scene)].nodes[0])];
    return g.meshes[static_cast<std::size_t>(n.mesh)].primitives[0];
  };
  // The pattern scene: x = (500 - u) / 1000 of the unmirrored piece's, y alike, every triangle
  // counter-clockwise (positive area) although the placed UVs run clockwise.
  const Eigen::MatrixXd P = floats(m, prim(m, 1).attributes.at("POSITION"), 3);
  const Eigen::MatrixXd Pq = floats(q, prim(q, 1).attributes.at("POSITION"), 3);
  ASSERT_EQ(P.rows(), Pq.rows());
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    EXPECT_NEAR(P(i, 0), 0.5 - Pq(i, 0), 1e-6);
    EXPECT_NEAR(P(i, 1), Pq(i, 1), 1e-7);
  }
  const std::vector<int> I = indices(m, prim(m, 1).indices), Iq = indices(q, prim(q, 1).indices);
  ASSERT_EQ(I.size(), Iq.size());
  int ccw = 0;
  for (std::size_t t = 0; t < I.size(); t += 3) {
    const Eigen::Vector2d a = P.row(I[t]).head<2>(), b = P.row(I[t + 1]).head<2>(), c = P.row(I[t + 2]).head<2>();
    const Eigen::Vector2d e = b - a, g = c - a;
    ccw += e.x() * g.y() - e.y() * g.x() > 0 ? 1 : 0;
  }
  EXPECT_EQ(ccw, static_cast<int>(I.size() / 3));
  // The surface scene keeps its winding and positions; TEXCOORD_0 is the mirror image in tiles.
  EXPECT_EQ(indices(m, prim(m, 0).indices), Iq);
  EXPECT_EQ(floats(m, prim(m, 0).attributes.at("POSITION"), 3), floats(q, prim(q, 0).attributes.at("POSITION"), 3));
  const Eigen::MatrixXd T = floats(m, prim(m, 0).attributes.at("TEXCOORD_0"), 2);
  const Eigen::MatrixXd Tq = floats(q, prim(q, 0).attributes.at("TEXCOORD_0"), 2);
  for (Eigen::Index i = 0; i < T.rows(); ++i) {
    EXPECT_NEAR(T(i, 0), 50.0 - Tq(i, 0), 1e-4);
    EXPECT_NEAR(T(i, 1), Tq(i, 1), 1e-5);
  }
}

TEST(GltfFlattening, RefusesATileThatIsNotPositive) {
  EXPECT_THROW(gltf_flattening_bytes(cone_geodesic(), true, "x.glb", options(GltfLayout::surface, 0)), InvalidInput);
  EXPECT_THROW(gltf_flattening_bytes(Flattening{}, true, "x.glb"), InvalidInput);
}

}  // namespace
}  // namespace unfurl
