// The viewer state's GPU side (app_state.h) in an offscreen OSMesa context: what reaches the buffers
// after a computation, how a re-flattening is uploaded (issue 5), and how a failed edit is undone.
#include "app_state.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "picking.h"
#include "render/osmesa_context.h"

namespace unfurl::viewer {
namespace {

using Family = InitialCurve::Family;

// Polls the worker until an outcome has been applied (the test's timeout bounds the wait).
void apply_next(AppState& state) {
  while (!apply_worker_result(state, 1600, 1000)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void sphere_relax(AppState& state) {
  state.surface = SurfaceSpec{"sphere", {}, 33, 17};
  state.method = "relax";
  state.pieces.auto_cover = false;
  add_piece(state.pieces, {Family::U, 8, 0, -1}, {0.05, 0.05});
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(AppState, FirstResultIsUploadedPerPieceAndReRelaxingRewritesOnlyUvs) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  sphere_relax(state);
  request_flatten(state);
  apply_next(state);
  ASSERT_TRUE(state.result);
  ASSERT_EQ(state.flat_gpu.size(), 1u);
  ASSERT_TRUE(state.catmull_gpu);
  EXPECT_TRUE(starts_with(state.last_upload, "uploaded 1 of 1 pieces")) << state.last_upload;
  EXPECT_EQ(state.flat_gpu[0]->buffers.num_faces(), assembled_mesh(state.result->flat).num_faces());
  const FlatChartGpu* flat_before = state.flat_gpu[0].get();
  const Eigen::AlignedBox2d uv_before = flat_before->buffers.uv_bounds();
  const std::size_t bytes_before = flat_before->buffers.bytes_uploaded();

  state.options.relax.max_iterations = 0;  // same rectangle, other flat points
  request_flatten(state);
  apply_next(state);
  EXPECT_NE(state.last_upload.find("UVs rewritten 1"), std::string::npos) << state.last_upload;
  ASSERT_EQ(state.flat_gpu.size(), 1u);
  EXPECT_EQ(state.flat_gpu[0].get(), flat_before);
  EXPECT_FALSE(flat_before->buffers.uv_bounds().isApprox(uv_before));
  // Exactly the UV attribute again: 2 floats per corner.
  EXPECT_EQ(flat_before->buffers.bytes_uploaded() - bytes_before,
            sizeof(float) * 2 * static_cast<std::size_t>(flat_before->buffers.num_gl_vertices()));

  request_flatten(state);  // nothing changed
  apply_next(state);
  EXPECT_EQ(state.last_upload, "unchanged");
}

// Issue 5, the slider drag of the pieces panel: a new threshold for piece 1 of three changes its
// triangles, so its buffers are uploaded again; the other pieces keep theirs (bytes unchanged), at
// most moved by a shift, and the heat refresh rewrites only the pieces whose values changed.
TEST(AppState, AThresholdDragUploadsOnlyThatPiece) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  state.surface = SurfaceSpec{"sphere", {}, 33, 17};
  state.method = "geodesic";
  state.pieces.auto_cover = false;
  add_piece(state.pieces, {Family::U, 4, 0, -1}, {0.05, 0.05});
  add_piece(state.pieces, {Family::U, 14, 0, -1}, {0.05, 0.05});
  add_piece(state.pieces, {Family::U, 26, 0, -1}, {0.05, 0.05});
  state.heat_field = "isometric";
  request_flatten(state);
  apply_next(state);
  prepare_scene(state);
  ASSERT_EQ(state.flat_gpu.size(), 3u);
  EXPECT_EQ(state.last_heat_upload, "3 of 3 pieces");
  std::vector<const FlatChartGpu*> before;
  std::vector<std::size_t> bytes;
  for (const auto& p : state.flat_gpu) {
    before.push_back(p.get());
    bytes.push_back(p->buffers.bytes_uploaded());
  }
  const int faces_before = state.flat_gpu[1]->buffers.num_faces();

  state.pieces.specs[1].grow = GrowOptions{0.3, 0.3};
  request_flatten(state);
  apply_next(state);
  ASSERT_EQ(state.flat_gpu.size(), 3u);
  EXPECT_TRUE(starts_with(state.last_upload, "uploaded 1 of 3 pieces")) << state.last_upload;
  EXPECT_GT(state.flat_gpu[1]->buffers.num_faces(), faces_before);
  EXPECT_NE(state.flat_gpu[1].get(), before[1]);
  for (size_t k : {size_t{0}, size_t{2}}) {
    EXPECT_EQ(state.flat_gpu[k].get(), before[k]) << k;
    EXPECT_EQ(state.flat_gpu[k]->buffers.bytes_uploaded(), bytes[k]) << k;
  }
  // What the scene draws is the new layout: every piece's UVs plus its shift are the new UVs.
  prepare_scene(state);
  ASSERT_EQ(state.scene.flat.size(), 3u);
  const std::vector<Chart>& now = state.result->flat.charts;
  ASSERT_EQ(now.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const render::PlacedMesh& m = state.scene.flat[k];
    EXPECT_EQ(m.mesh, &state.flat_gpu[k]->buffers);
    EXPECT_EQ(m.piece, static_cast<int>(k));
    const Eigen::AlignedBox2d shown(m.mesh->uv_bounds().min() + m.uv_offset, m.mesh->uv_bounds().max() + m.uv_offset);
    const MatrixX2d placed = now[k].placement.apply(now[k].mesh.UV);
    const Eigen::Vector2d lo = placed.colwise().minCoeff().transpose();
    const Eigen::Vector2d hi = placed.colwise().maxCoeff().transpose();
    EXPECT_NEAR((shown.min() - lo).norm(), 0.0, 1e-9) << k;
    EXPECT_NEAR((shown.max() - hi).norm(), 0.0, 1e-9) << k;
  }
  // Isometric distortion is per triangle: the two kept pieces' values did not change.
  EXPECT_EQ(state.last_heat_upload, "1 of 3 pieces");
  for (size_t k : {size_t{0}, size_t{2}}) EXPECT_EQ(state.flat_gpu[k]->buffers.bytes_uploaded(), bytes[k]) << k;
}

// What a file dropped on the window does: the mesh replaces the surface, the picks go, a grid-only
// method falls back to catmull (the file's own UVs), and a bad file is reported, not fatal.
TEST(AppState, ADroppedMeshFileReplacesTheSurfaceAndItsPicks) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  sphere_relax(state);
  request_flatten(state);
  apply_next(state);
  ASSERT_TRUE(state.result);
  const std::string path = ::testing::TempDir() + "/dropped.obj";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_TRUE(f);
    std::fputs("v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n",
               f);
    std::fclose(f);
  }
  // The mesh piece methods follow the piece list as on a grid: without automatic cover (sphere_relax
  // turned it off) only picked curves would grow pieces.
  state.pieces.auto_cover = true;
  open_mesh_file(state, path);
  EXPECT_TRUE(state.pieces.specs.empty());
  EXPECT_EQ(state.method, "relax");  // relax works on meshes too (issue 13): the method is kept
  apply_next(state);
  ASSERT_TRUE(state.result);
  EXPECT_EQ(assembled_mesh(state.result->flat).num_faces(), 2);
  EXPECT_EQ(state.result->flat.num_pieces, 1);  // a flat square is one piece
  EXPECT_TRUE(state.error.empty()) << state.error;
  open_mesh_file(state, ::testing::TempDir() + "/no-such-file.obj");
  apply_next(state);
  EXPECT_NE(state.error.find("no-such-file.obj"), std::string::npos) << state.error;
  EXPECT_EQ(state.error.find('\n'), std::string::npos);
}

TEST(AppState, AClashingPickIsReportedAndUndone) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  sphere_relax(state);
  request_flatten(state);
  apply_next(state);
  const int faces = state.flat_gpu[0]->buffers.num_faces();
  ASSERT_TRUE(pick_curve(state, InitialCurve{Family::U, 8 + 1, 0, -1}));  // inside the first piece
  EXPECT_EQ(state.pieces.specs.size(), 2u);
  apply_next(state);
  EXPECT_EQ(state.status, "failed");
  EXPECT_NE(state.error.find("u=9"), std::string::npos) << state.error;
  EXPECT_EQ(state.pieces.specs.size(), 1u);
  EXPECT_EQ(state.flat_gpu[0]->buffers.num_faces(), faces);
  EXPECT_FALSE(pick_curve(state, InitialCurve{Family::U, 8, 0, -1}));  // already picked
}

TEST(AppState, SelectedPieceIsHighlightedAlongItsInitialCurve) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  sphere_relax(state);
  request_flatten(state);
  apply_next(state);
  prepare_scene(state);
  EXPECT_EQ(state.scene.highlight, nullptr);
  state.selected_piece = 0;
  prepare_scene(state);
  ASSERT_NE(state.scene.highlight, nullptr);
  const auto expected = curve_segments(*state.result->source->grid,
                                       std::get<InitialCurve>(state.result->flat.charts[0].figures.initial_curve));
  EXPECT_EQ(state.scene.highlight->num_segments(), static_cast<int>(expected.size()));
  ASSERT_EQ(state.scene.flat.size(), 1u);
  EXPECT_EQ(state.scene.flat[0].mesh, &state.flat_gpu[0]->buffers);
  state.hover.curve = InitialCurve{Family::V, 8, 0, -1};  // the hovered curve wins
  prepare_scene(state);
  EXPECT_EQ(state.scene.highlight->num_segments(), 32);  // the equator, 32 chords
}

}  // namespace
}  // namespace unfurl::viewer
