// One MeshBuffers per piece (placed_mesh.h, issue 5): a flattening drawn piece by piece, with the
// whole mesh's normals, gives the same image as the whole mesh in every view; a piece moved by
// uv_offset instead of re-uploaded lands where its moved UVs would; and the scene's checks and
// bounds cover the list.
#include "render/placed_mesh.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/analysis/scalar_fields.h"
#include "core/error.h"
#include "core/flatten/charts/piece_meshes.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "gl_fixture.h"
#include "golden.h"
#include "render/scene.h"

namespace unfurl::render {
namespace {

struct Flattened {
  SampledGrid grid;
  SurfacePtr surface;
  Flattening flat;
  TriMesh catmull;
};

Flattened sphere() {
  Flattened f{sample_grid(*make_builtin_surface("sphere"), 25, 13), make_builtin_surface("sphere"), {}, {}};
  f.flat = flatten_grid(f.grid, "geodesic");
  f.catmull = assembled_mesh(flatten_grid(f.grid, "catmull"));
  return f;
}

// The pieces of `flat` as buffers; each piece's UVs moved by -shift[k] (the offset puts them back),
// then turned on the CPU by `turn` radians (ChartPlacement::apply, the core's placement).
std::vector<std::unique_ptr<MeshBuffers>> piece_buffers(const Flattening& flat, const Eigen::VectorXd& face_field,
                                                        const std::vector<Eigen::Vector2d>& shift = {},
                                                        double turn = 0, bool mirror = false) {
  const MatrixX3d normals = area_weighted_normals(assembled_mesh(flat));
  std::vector<std::unique_ptr<MeshBuffers>> out;
  for (PieceMesh& p : split_pieces(flat)) {
    MeshFields f;
    f.piece = Eigen::VectorXi::Zero(p.mesh.num_faces());  // the scene's PlacedMesh::piece sets the id
    f.vertex_normal.resize(static_cast<Eigen::Index>(p.vertices.size()), 3);
    for (size_t i = 0; i < p.vertices.size(); ++i)
      f.vertex_normal.row(static_cast<Eigen::Index>(i)) = normals.row(p.vertices[i]);
    f.face_scalar.resize(static_cast<Eigen::Index>(p.faces.size()));
    for (size_t i = 0; i < p.faces.size(); ++i) f.face_scalar[static_cast<Eigen::Index>(i)] = face_field[p.faces[i]];
    if (!shift.empty()) p.mesh.UV.rowwise() -= shift[static_cast<size_t>(p.piece)].transpose();
    if (turn != 0 || mirror) p.mesh.UV = ChartPlacement{Eigen::Vector2d::Zero(), turn, mirror}.apply(p.mesh.UV);
    out.push_back(std::make_unique<MeshBuffers>(p.mesh, f));
  }
  return out;
}

std::vector<PlacedMesh> placed(const std::vector<std::unique_ptr<MeshBuffers>>& b,
                               const std::vector<Eigen::Vector2d>& shift = {}, double turn = 0, bool mirror = false) {
  std::vector<PlacedMesh> out;
  for (size_t k = 0; k < b.size(); ++k)
    out.push_back({b[k].get(), shift.empty() ? Eigen::Vector2d::Zero() : shift[k], static_cast<int>(k), turn, mirror});
  return out;
}

Scene scene_for(ViewMode mode, const MeshBuffers& catmull, const std::vector<PlacedMesh>& flat, int w, int h) {
  Scene s;
  s.mode = mode;
  s.catmull = &catmull;
  s.flat = flat;
  s.camera = OrbitCamera::framing(bounds(flat), mode == ViewMode::split ? 0.5 * w / h : double(w) / h, -0.9, 0.45);
  s.pattern_camera = PatternCamera::framing(uv_bounds(flat), double(w) / h, 0.06);
  s.texture.square = 8;
  s.catmull_square = 8;
  s.surface.color_pieces = true;
  s.heat.title = "area";
  return s;
}

TEST(PlacedMesh, PiecesDrawnOneByOneLookLikeTheWholeMeshInEveryView) {
  const Flattened f = sphere();
  ASSERT_GT(f.flat.num_pieces, 2);
  const Eigen::VectorXd area = compute_field("area", {&f.flat, &f.grid, f.surface.get()});
  constexpr int w = 320, h = 200;
  test::GlTestContext gl(w, h);
  MeshFields whole_fields;
  whole_fields.piece = f.flat.piece;
  whole_fields.face_scalar = area;
  const MeshBuffers whole(assembled_mesh(f.flat), whole_fields), catmull(f.catmull);
  const auto parts = piece_buffers(f.flat, area);
  for (ViewMode mode : {ViewMode::flat, ViewMode::split, ViewMode::heat, ViewMode::pattern}) {
    const Image a = render_to_image(gl.context, gl.renderer, scene_for(mode, catmull, {PlacedMesh{&whole}}, w, h));
    const Image b = render_to_image(gl.context, gl.renderer, scene_for(mode, catmull, placed(parts), w, h));
    // Same vertex data, same draw order, same normals: the same pixels.
    const test::GoldenResult r =
        test::compare_images(b, a, {0, 0.0}, test::test_output_dir(std::string("placed_") + view_mode_name(mode)));
    EXPECT_TRUE(r.passed) << view_mode_name(mode) << ": " << r.message;
  }
}

TEST(PlacedMesh, APieceMovedByItsOffsetIsDrawnWhereItsMovedUvsWouldBe) {
  const Flattened f = sphere();
  const Eigen::VectorXd area = compute_field("area", {&f.flat, &f.grid, f.surface.get()});
  constexpr int w = 320, h = 200;
  test::GlTestContext gl(w, h);
  const MeshBuffers catmull(f.catmull);
  std::vector<Eigen::Vector2d> shift;
  for (int k = 0; k < f.flat.num_pieces; ++k) shift.push_back(Eigen::Vector2d(37.25 * (k + 1), -11.5 * k));
  const auto baked = piece_buffers(f.flat, area);
  const auto moved = piece_buffers(f.flat, area, shift);  // UVs moved back by -shift, offset +shift
  for (ViewMode mode : {ViewMode::flat, ViewMode::pattern}) {
    const Image a = render_to_image(gl.context, gl.renderer, scene_for(mode, catmull, placed(baked), w, h));
    const Image b = render_to_image(gl.context, gl.renderer, scene_for(mode, catmull, placed(moved, shift), w, h));
    // float(u - t) + float(t) differs from float(u) by rounding only: a few pixels on square edges.
    const test::GoldenResult r = test::compare_images(
        b, a, {8, 0.002}, test::test_output_dir(std::string("placed_moved_") + view_mode_name(mode)));
    EXPECT_TRUE(r.passed) << view_mode_name(mode) << ": " << r.message;
  }
  // Without the offsets the pieces are somewhere else: the check above can fail.
  const Image wrong = render_to_image(gl.context, gl.renderer, scene_for(ViewMode::flat, catmull, placed(moved), w, h));
  const Image right = render_to_image(gl.context, gl.renderer, scene_for(ViewMode::flat, catmull, placed(baked), w, h));
  EXPECT_FALSE(test::compare_images(wrong, right, {8, 0.002}, test::test_output_dir("placed_unmoved")).passed);
}

// Issue 15's nesting turns pieces by 180 degrees: the shader's turn (u_uv_rotation) must draw what
// the same turn applied to the UVs on the CPU draws, in the pattern and on the textured surface.
TEST(PlacedMesh, APieceTurnedByPiIsDrawnAsItsUvsTurnedOnTheCpu) {
  const Flattened f = sphere();
  const Eigen::VectorXd area = compute_field("area", {&f.flat, &f.grid, f.surface.get()});
  constexpr int w = 320, h = 200;
  constexpr double pi = 3.14159265358979323846;
  test::GlTestContext gl(w, h);
  const MeshBuffers catmull(f.catmull);
  const auto own = piece_buffers(f.flat, area);            // UVs in their own frame, turned by the shader
  const auto baked = piece_buffers(f.flat, area, {}, pi);  // UVs turned on the CPU, no turn in the shader
  const std::vector<PlacedMesh> turned = placed(own, {}, pi), cpu = placed(baked);
  // The same pattern box, so that both draw with one camera (PatternCamera framing reads it).
  // (Absolute: a corner of the box lies at the origin, where a relative comparison asks for zero.)
  EXPECT_LT((uv_bounds(turned).min() - uv_bounds(cpu).min()).norm(), 1e-9) << uv_bounds(turned).min().transpose();
  EXPECT_LT((uv_bounds(turned).max() - uv_bounds(cpu).max()).norm(), 1e-9) << uv_bounds(turned).max().transpose();
  for (ViewMode mode : {ViewMode::flat, ViewMode::pattern}) {
    const Image a = render_to_image(gl.context, gl.renderer, scene_for(mode, catmull, cpu, w, h));
    const Image b = render_to_image(gl.context, gl.renderer, scene_for(mode, catmull, turned, w, h));
    // -float(u) is float(-u): the same vertex data reaches the rasteriser, the same pixels leave it.
    const test::GoldenResult r = test::compare_images(
        b, a, {0, 0.0}, test::test_output_dir(std::string("placed_turned_") + view_mode_name(mode)));
    EXPECT_TRUE(r.passed) << view_mode_name(mode) << ": " << r.message;
  }
  // Unturned, the pieces lie elsewhere: the comparison above can fail.
  Scene unturned = scene_for(ViewMode::pattern, catmull, placed(own), w, h);
  unturned.pattern_camera = scene_for(ViewMode::pattern, catmull, cpu, w, h).pattern_camera;
  EXPECT_FALSE(
      test::compare_images(render_to_image(gl.context, gl.renderer, unturned),
                           render_to_image(gl.context, gl.renderer, scene_for(ViewMode::pattern, catmull, cpu, w, h)),
                           {8, 0.002}, test::test_output_dir("placed_unturned"))
          .passed);
}

// --mirror-pieces lays pieces mirrored (ChartPlacement::mirror): the shader's reflection (u_uv_rotation
// = R M) draws what the mirrored UVs draw from the CPU, in the pattern and on the textured surface.
TEST(PlacedMesh, AMirroredPieceIsDrawnAsItsUvsMirroredOnTheCpu) {
  const Flattened f = sphere();
  const Eigen::VectorXd area = compute_field("area", {&f.flat, &f.grid, f.surface.get()});
  constexpr int w = 320, h = 200;
  test::GlTestContext gl(w, h);
  const MeshBuffers catmull(f.catmull);
  const auto own = piece_buffers(f.flat, area);
  const auto baked = piece_buffers(f.flat, area, {}, 0, true);  // u -> -u on the CPU
  const std::vector<PlacedMesh> mirrored = placed(own, {}, 0, true), cpu = placed(baked);
  EXPECT_TRUE(uv_placement_matrix(mirrored[0]).isApprox(ChartPlacement{{}, 0, true}.linear(), 1e-15));
  EXPECT_LT((uv_bounds(mirrored).min() - uv_bounds(cpu).min()).norm(), 1e-9) << uv_bounds(mirrored).min().transpose();
  EXPECT_LT((uv_bounds(mirrored).max() - uv_bounds(cpu).max()).norm(), 1e-9) << uv_bounds(mirrored).max().transpose();
  for (ViewMode mode : {ViewMode::flat, ViewMode::pattern}) {
    const Image a = render_to_image(gl.context, gl.renderer, scene_for(mode, catmull, cpu, w, h));
    const Image b = render_to_image(gl.context, gl.renderer, scene_for(mode, catmull, mirrored, w, h));
    const test::GoldenResult r = test::compare_images(
        b, a, {0, 0.0}, test::test_output_dir(std::string("placed_mirrored_") + view_mode_name(mode)));
    EXPECT_TRUE(r.passed) << view_mode_name(mode) << ": " << r.message;
  }
  // Unmirrored, the pieces lie elsewhere: the comparison above can fail.
  Scene plain = scene_for(ViewMode::pattern, catmull, placed(own), w, h);
  plain.pattern_camera = scene_for(ViewMode::pattern, catmull, cpu, w, h).pattern_camera;
  EXPECT_FALSE(
      test::compare_images(render_to_image(gl.context, gl.renderer, plain),
                           render_to_image(gl.context, gl.renderer, scene_for(ViewMode::pattern, catmull, cpu, w, h)),
                           {8, 0.002}, test::test_output_dir("placed_unmirrored"))
          .passed);
}

TEST(PlacedMesh, BoundsOfATurnedPieceAreItsTurnedBoxMoved) {
  const Flattened f = sphere();
  const Eigen::VectorXd area = compute_field("area", {&f.flat, &f.grid, f.surface.get()});
  test::GlTestContext gl(16, 16);
  const auto parts = piece_buffers(f.flat, area);
  const Eigen::AlignedBox2d own = parts[0]->uv_bounds();
  const Eigen::Vector2d t(100, -20);
  const Eigen::AlignedBox2d half = uv_bounds({PlacedMesh{parts[0].get(), t, 0, 3.14159265358979323846}});
  // Turned by pi: p -> -p, so the box is [-max, -min], then moved by t.
  EXPECT_TRUE(half.min().isApprox(-own.max() + t, 1e-12)) << half.min().transpose();
  EXPECT_TRUE(half.max().isApprox(-own.min() + t, 1e-12)) << half.max().transpose();
  // Turned by pi/2: (u, v) -> (-v, u).
  const Eigen::AlignedBox2d quarter = uv_bounds({PlacedMesh{parts[0].get(), t, 0, 0.5 * 3.14159265358979323846}});
  EXPECT_TRUE(quarter.min().isApprox(Eigen::Vector2d(-own.max().y(), own.min().x()) + t, 1e-12));
  EXPECT_TRUE(quarter.max().isApprox(Eigen::Vector2d(-own.min().y(), own.max().x()) + t, 1e-12));
  // Any turn: the box holds every placed UV corner the buffers were given.
  const double turn = 0.3;
  const Eigen::AlignedBox2d any = uv_bounds({PlacedMesh{parts[0].get(), t, 0, turn}});
  const MatrixX2d placed_uv = ChartPlacement{t, turn}.apply(split_pieces(f.flat)[0].mesh.UV);
  for (Eigen::Index r = 0; r < placed_uv.rows(); ++r)
    EXPECT_TRUE(any.contains(Eigen::Vector2d(placed_uv.row(r).transpose()))) << r;
  EXPECT_TRUE(uv_rotation_matrix(turn).isApprox(Eigen::Rotation2Dd(turn).toRotationMatrix(), 1e-15));
}

TEST(PlacedMesh, BoundsAndRangesCoverEveryPieceWithItsOffset) {
  const Flattened f = sphere();
  const Eigen::VectorXd area = compute_field("area", {&f.flat, &f.grid, f.surface.get()});
  test::GlTestContext gl(16, 16);
  std::vector<Eigen::Vector2d> shift(static_cast<size_t>(f.flat.num_pieces), Eigen::Vector2d::Zero());
  shift.back() = Eigen::Vector2d(1000, 0);
  const auto parts = piece_buffers(f.flat, area);
  const std::vector<PlacedMesh> list = placed(parts, shift);
  Eigen::AlignedBox2d expect;
  expect.setEmpty();
  for (size_t k = 0; k < parts.size(); ++k) {
    expect.extend(parts[k]->uv_bounds().min() + shift[k]);
    expect.extend(parts[k]->uv_bounds().max() + shift[k]);
  }
  EXPECT_TRUE(uv_bounds(list).isApprox(expect));
  EXPECT_GT(uv_bounds(list).max().x(), 1000.0);
  Eigen::AlignedBox3d b3;
  b3.setEmpty();
  const MatrixX3d V = assembled_mesh(f.flat).V;
  for (Eigen::Index v = 0; v < V.rows(); ++v) b3.extend(Eigen::Vector3d(V.row(v).transpose()));
  EXPECT_TRUE(bounds(list).isApprox(b3));
  const std::optional<ScalarRange> r = scalar_range(list, false);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->min, area.minCoeff());
  EXPECT_DOUBLE_EQ(r->max, area.maxCoeff());
  EXPECT_FALSE(scalar_range(list, true));  // no vertex field
  EXPECT_TRUE(uv_bounds({}).isEmpty());
}

TEST(PlacedMesh, AnEmptyListOrABadOffsetIsRefusedBeforeDrawing) {
  const Flattened f = sphere();
  test::GlTestContext gl(16, 16);
  const MeshBuffers whole(assembled_mesh(f.flat));
  Scene s;
  s.mode = ViewMode::flat;
  try {
    render_to_image(gl.context, gl.renderer, s);
    ADD_FAILURE() << "an empty Scene::flat was drawn";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("Scene::flat"), std::string::npos) << e.what();
  }
  s.flat = {PlacedMesh{&whole, Eigen::Vector2d(std::nan(""), 0.0)}};
  EXPECT_THROW(render_to_image(gl.context, gl.renderer, s), InvalidInput);
  s.flat = {PlacedMesh{&whole, Eigen::Vector2d::Zero(), -1, std::nan("")}};
  EXPECT_THROW(render_to_image(gl.context, gl.renderer, s), InvalidInput);
  MeshFields bad;
  bad.vertex_normal = MatrixX3d::Zero(3, 3);
  EXPECT_THROW(MeshBuffers(assembled_mesh(f.flat), bad), InvalidInput);
}

}  // namespace
}  // namespace unfurl::render
