#include "render/mesh_buffers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <type_traits>

#include "core/error.h"
#include "core/mesh/uv_charts.h"
#include "gl_fixture.h"
#include "render/scene.h"
#include "test_meshes.h"

namespace unfurl::render {
namespace {

using test::make_plane;

constexpr double kPi = std::numbers::pi;

// The GL classes hold their names in GlName handles: their defaulted moves are noexcept, so that
// containers move rather than copy them.
static_assert(std::is_nothrow_move_constructible_v<MeshBuffers> && std::is_nothrow_move_assignable_v<MeshBuffers>);
static_assert(std::is_nothrow_move_constructible_v<LineBuffers> && !std::is_copy_constructible_v<LineBuffers>);
static_assert(!std::is_copy_constructible_v<MeshBuffers> && !std::is_copy_assignable_v<MeshBuffers>);

TEST(MeshBuffers, SplitsEveryCornerIntoItsOwnGlVertex) {
  test::GlTestContext gl(8, 8);
  const TriMesh sphere = test::make_uv_sphere(10.0, 12, 8);
  const MeshBuffers mesh(sphere);
  EXPECT_EQ(mesh.num_vertices(), sphere.num_vertices());
  EXPECT_EQ(mesh.num_faces(), sphere.num_faces());
  EXPECT_EQ(mesh.num_gl_vertices(), 3 * sphere.num_faces());
  EXPECT_TRUE(mesh.has_uv());
  EXPECT_EQ(mesh.num_pieces(), 1);
  EXPECT_TRUE(mesh.bounds().min().isApprox(Eigen::Vector3d(-10, -10, -10), 0.05));
  EXPECT_TRUE(mesh.uv_bounds().max().isApprox(Eigen::Vector2d(1, 1)));
}

TEST(MeshBuffers, OutlineIsTheUvBoundary) {
  test::GlTestContext gl(8, 8);
  EXPECT_EQ(MeshBuffers(make_plane(30, 20, 3, 2)).uv_outline().num_segments(), 2 * (3 + 2));
  // Two islands: each has its own outline, the shared 3D edge is a cut in UV.
  EXPECT_EQ(MeshBuffers(test::make_two_pieces(10, 10, 2, 2, 5.0)).uv_outline().num_segments(), 16);
  // Without UVs there is no outline.
  TriMesh no_uv = make_plane(10, 10, 1, 1);
  no_uv.UV.resize(0, 2);
  no_uv.FUV.resize(0, 3);
  const MeshBuffers bare(no_uv);
  EXPECT_FALSE(bare.has_uv());
  EXPECT_EQ(bare.uv_outline().num_segments(), 0);
}

TEST(MeshBuffers, RejectsBadInputNamingTheElement) {
  test::GlTestContext gl(8, 8);
  TriMesh m = make_plane(10, 10, 1, 1);
  m.F(1, 2) = 17;
  try {
    MeshBuffers bad(m);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("F(1, 2) = 17"), std::string::npos) << e.what();
  }
  m = make_plane(10, 10, 1, 1);
  m.FUV(0, 0) = -1;
  EXPECT_THROW(MeshBuffers{m}, InvalidInput);
  m = make_plane(10, 10, 1, 1);
  m.V(2, 1) = std::nan("");
  EXPECT_THROW(MeshBuffers{m}, InvalidInput);
  m = make_plane(10, 10, 1, 1);
  MeshFields f;
  f.face_scalar = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(MeshBuffers(m, f), InvalidInput);
  EXPECT_THROW(MeshBuffers(TriMesh{}), InvalidInput);
  const MeshBuffers ok(m);
  EXPECT_THROW(const_cast<MeshBuffers&>(ok).update_uv(MatrixX2d::Zero(2, 2)), InvalidInput);  // not every UV row
  EXPECT_THROW(const_cast<MeshBuffers&>(ok).update_uv(m.UV, 1, static_cast<int>(m.UV.rows())), InvalidInput);
  EXPECT_THROW(const_cast<MeshBuffers&>(ok).update_face_scalar(1, Eigen::VectorXd::Zero(2)), InvalidInput);
}

TEST(MeshBuffers, DefaultPiecesAreTheUvCharts) {
  test::GlTestContext gl(8, 8);
  const TriMesh plane = make_plane(10, 10, 3, 3);
  EXPECT_EQ(uv_charts(plane).chart.maxCoeff(), 0);
  EXPECT_EQ(MeshBuffers(plane).num_pieces(), 1);
  const TriMesh two = test::make_two_pieces(10, 10, 2, 2, 1.0);
  const Eigen::VectorXi ids = uv_charts(two).chart;
  EXPECT_EQ(ids.head(8), Eigen::VectorXi::Zero(8));
  EXPECT_EQ(ids.tail(8), Eigen::VectorXi::Ones(8));
  EXPECT_EQ(MeshBuffers(two).num_pieces(), 2);
  // Without UVs the whole mesh is one piece.
  TriMesh no_uv = plane;
  no_uv.UV.resize(0, 2);
  no_uv.FUV.resize(0, 3);
  EXPECT_EQ(MeshBuffers(no_uv).num_pieces(), 1);
}

TEST(MeshBuffers, ShadesWithTheCoreAreaWeightedNormals) {
  // Two faces of very different areas around vertex 0: area weights tilt its normal to the large one.
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 10, 0, 0, 0, 10, 0, 0, -1, 1;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 3, 1;
  const MatrixX3d n = area_weighted_normals(m);
  const Eigen::Vector3d big(0, 0, 100), small = Eigen::Vector3d(0, -1, 1).cross(Eigen::Vector3d(10, 0, 0));
  EXPECT_TRUE(n.row(0).transpose().isApprox((big + small).normalized(), 1e-12));
  EXPECT_EQ(n.row(2), Eigen::RowVector3d(0, 0, 1));
  // A vertex in no face gets (0, 0, 1), a unit vector the shader can use.
  m.V.conservativeResize(5, 3);
  m.V.row(4) << 5, 5, 5;
  EXPECT_EQ(area_weighted_normals(m).row(4), Eigen::RowVector3d(0, 0, 1));
}

// Updates of a vertex, UV or scalar range show up in the next frame.
class MeshBufferUpdates : public ::testing::Test {
 protected:
  MeshBufferUpdates() : gl_(100, 100, 0), plane_(make_plane(100, 100, 2, 2)) {}

  Scene top_view(const MeshBuffers& mesh) const {
    Scene s;
    s.flat = {PlacedMesh{&mesh}};
    s.camera.target = {50, 50, 0};
    s.camera.yaw = -kPi / 2;
    s.camera.pitch = kPi / 2;
    s.camera.distance = 100 / (2.0 * std::tan(0.5 * s.camera.fov_y));
    s.camera.scene_radius = 150;
    s.surface.lighting = false;
    s.texture.color_a = {1, 1, 1};
    s.texture.color_b = {0, 0, 0};
    s.background = {0, 0, 1};
    return s;
  }

  test::GlTestContext gl_;
  TriMesh plane_;
};

TEST_F(MeshBufferUpdates, ChangedUvsShiftTheTexture) {
  MeshBuffers mesh(plane_);
  Scene s = top_view(mesh);
  const Rgba8 before = render_to_image(gl_.context, gl_.renderer, s).at(5, 94);  // UV ~ (5, 5): light
  EXPECT_EQ(before[0], 255);
  MatrixX2d uv = plane_.UV;
  uv.col(0).array() += 10.0;  // shift by one square: the colours swap
  mesh.update_uv(uv);
  EXPECT_EQ(render_to_image(gl_.context, gl_.renderer, s).at(5, 94)[0], 0);
  EXPECT_DOUBLE_EQ(mesh.uv_bounds().min().x(), 10.0);
  // A range update uploads the corners of its rows only, and the bounds follow every row given.
  const std::size_t before_range = mesh.bytes_uploaded();
  uv.row(0) << -5.0, -7.0;
  mesh.update_uv(uv, 0, 1);
  int lo = 3 * mesh.num_faces(), hi = -1;  // the span of corners that UV 0 feeds
  for (int c = 0; c < 3 * mesh.num_faces(); ++c)
    if (plane_.FUV(c / 3, c % 3) == 0) lo = std::min(lo, c), hi = std::max(hi, c);
  EXPECT_EQ(mesh.bytes_uploaded() - before_range, 2 * sizeof(float) * static_cast<std::size_t>(hi - lo + 1));
  EXPECT_LT(hi - lo + 1, 3 * mesh.num_faces());
  EXPECT_DOUBLE_EQ(mesh.uv_bounds().min().x(), -5.0);
  EXPECT_DOUBLE_EQ(mesh.uv_bounds().min().y(), -7.0);
}

TEST_F(MeshBufferUpdates, ChangedScalarsRecolourTheHeatMap) {
  MeshBuffers mesh(plane_);
  Scene s = top_view(mesh);
  s.mode = ViewMode::heat;
  s.heat.auto_range = false;
  s.heat.legend = false;
  mesh.update_face_scalar(0, Eigen::VectorXd::Zero(mesh.num_faces()));
  const Rgba8 low = test::to_rgba8(colormap_color(ColormapKind::viridis, 0.0));
  EXPECT_LE(test::rgb_distance(render_to_image(gl_.context, gl_.renderer, s).at(50, 50), low), 2);
  mesh.update_face_scalar(0, Eigen::VectorXd::Ones(mesh.num_faces()));
  const Rgba8 high = test::to_rgba8(colormap_color(ColormapKind::viridis, 1.0));
  EXPECT_LE(test::rgb_distance(render_to_image(gl_.context, gl_.renderer, s).at(50, 50), high), 2);

  s.heat.location = ScalarLocation::vertex;
  mesh.update_vertex_scalar(0, Eigen::VectorXd::Constant(mesh.num_vertices(), 0.5));
  const Rgba8 mid = test::to_rgba8(colormap_color(ColormapKind::viridis, 0.5));
  EXPECT_LE(test::rgb_distance(render_to_image(gl_.context, gl_.renderer, s).at(50, 50), mid), 2);
  EXPECT_DOUBLE_EQ(mesh.vertex_scalar_range()->max, 0.5);
}

}  // namespace
}  // namespace unfurl::render
