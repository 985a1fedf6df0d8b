// Golden image of the curve tool (issue 14, part 5): seam curves clicked on a sphere mesh, drawn on
// the shaded surface as drawn (jagged, red, crosses at the clicks) and smoothed (green). Regenerate
// with `cmake --build build --target update_goldens` (tests/golden/README.md).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>

#include "app_state.h"
#include "core/io/mesh_file.h"
#include "curve_actions.h"
#include "curve_script.h"
#include "golden.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "support/small_meshes.h"

namespace unfurl::viewer {
namespace {

TEST(CurveToolGolden, JaggedAndSmoothedCurvesOnASphere) {
  constexpr int w = 320, h = 240;
  render::OsmesaContext gl(w, h);
  const std::string reason = render::test::golden_skip_reason();
  if (!reason.empty()) GTEST_SKIP() << reason;
  render::Renderer renderer(render::RendererOptions{4});
  const std::string path = (std::filesystem::temp_directory_path() / "unfurl_curve_golden_sphere.obj").string();
  TriMesh mesh = test::icosphere(4);
  mesh.V *= 50.0;
  write_mesh(path, mesh);
  {
    AppState state;
    state.use_mesh = true;
    state.mesh_path = path;
    state.method = "catmull";
    state.curve_tool.mesh_path = path;
    state.scene.mode = render::ViewMode::catmull;
    state.scene.texture.kind = render::TextureKind::plain;
    state.layout.scene = WindowRect{0, 0, w, h};
    request_flatten(state);
    while (!apply_worker_result(state, w, h)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    state.scene.camera.zoom(0.6);  // the sphere about 100 pixels in radius
    // A closed curve of 6 clicks around the centre and an open one of 3 above it.
    for (int k = 0; k < 6; ++k) {
      const double a = 2 * M_PI * k / 6;
      ASSERT_TRUE(click_curve_point(state, w / 2.0 + 80 * std::cos(a), h / 2.0 + 55 * std::sin(a)));
    }
    ASSERT_TRUE(close_curve(state.curve_tool, *state.source_graph));
    for (const double x : {105.0, 160.0, 215.0}) ASSERT_TRUE(click_curve_point(state, x, x == 160.0 ? 45 : 58));
    finish_curve(state.curve_tool);
    state.curve_tool.smoothing.max_deviation = 0.6 * state.source_graph->mean_edge;
    state.scene.background = {0.97f, 0.97f, 0.97f};
    prepare_scene(state);
    // The smoothing runs off the frame: later frames show it when it is ready.
    while (curve_smoothing_busy(state)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      prepare_scene(state);
    }
    ASSERT_EQ(state.curve_lines.serial, state.curve_tool.serial);
    ASSERT_TRUE(state.curve_lines.jagged && state.curve_lines.smoothed);
    std::cout << curve_tool_report(state);
    const render::Image image = render::render_to_image(gl, renderer, state.scene);
    const render::test::GoldenResult r =
        render::test::compare_to_golden(image, "curve_tool_sphere", render::test::kShadedTolerance);
    EXPECT_TRUE(r.passed) << r.message;
    if (r.passed) std::cout << "[ golden   ] " << r.message << "\n";
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace unfurl::viewer
