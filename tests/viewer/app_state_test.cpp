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
  while (!apply_worker_result(state, 1.6)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void sphere_relax(AppState& state) {
  state.surface = SurfaceSpec{"sphere", {}, 33, 17};
  state.method = "relax";
  state.pieces.auto_cover = false;
  add_piece(state.pieces, {Family::U, 8, 0, -1}, {0.05, 0.05});
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(AppState, FirstResultIsUploadedWholeAndReRelaxingRewritesOnlyUvRows) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  sphere_relax(state);
  request_flatten(state);
  apply_next(state);
  ASSERT_TRUE(state.result);
  ASSERT_TRUE(state.flat_gpu && state.catmull_gpu);
  EXPECT_TRUE(starts_with(state.last_upload, "full upload")) << state.last_upload;
  EXPECT_EQ(state.flat_gpu->num_faces(), state.result->flat.mesh.num_faces());
  const render::MeshBuffers* flat_before = &*state.flat_gpu;
  const Eigen::AlignedBox2d uv_before = state.flat_gpu->uv_bounds();

  state.relax.max_iterations = 0;  // same rectangle, other flat points
  request_flatten(state);
  apply_next(state);
  EXPECT_TRUE(starts_with(state.last_upload, "UV rows")) << state.last_upload;
  EXPECT_EQ(&*state.flat_gpu, flat_before);
  EXPECT_FALSE(state.flat_gpu->uv_bounds().isApprox(uv_before));

  request_flatten(state);  // nothing changed
  apply_next(state);
  EXPECT_EQ(state.last_upload, "unchanged");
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
    std::fputs("v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n", f);
    std::fclose(f);
  }
  open_mesh_file(state, path);
  EXPECT_TRUE(state.pieces.specs.empty());
  EXPECT_EQ(state.method, "catmull");
  apply_next(state);
  ASSERT_TRUE(state.result);
  EXPECT_EQ(state.result->flat.mesh.num_faces(), 2);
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
  const int faces = state.flat_gpu->num_faces();
  ASSERT_TRUE(pick_curve(state, InitialCurve{Family::U, 8 + 1, 0, -1}));  // inside the first piece
  EXPECT_EQ(state.pieces.specs.size(), 2u);
  apply_next(state);
  EXPECT_EQ(state.status, "failed");
  EXPECT_NE(state.error.find("u=9"), std::string::npos) << state.error;
  EXPECT_EQ(state.pieces.specs.size(), 1u);
  EXPECT_EQ(state.flat_gpu->num_faces(), faces);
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
  const auto expected = curve_segments(*state.result->source->grid, state.result->pieces[0].curve);
  EXPECT_EQ(state.scene.highlight->num_segments(), static_cast<int>(expected.size()));
  EXPECT_EQ(state.scene.flat, &*state.flat_gpu);
  state.hover.curve = InitialCurve{Family::V, 8, 0, -1};  // the hovered curve wins
  prepare_scene(state);
  EXPECT_EQ(state.scene.highlight->num_segments(), 32);  // the equator, 32 chords
}

}  // namespace
}  // namespace unfurl::viewer
