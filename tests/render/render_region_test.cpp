// render_scene into a sub-rectangle of a larger framebuffer (RenderTarget's origin): the region gets
// exactly the image the same scene gives in a target of the region's size, the rest is untouched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "core/error.h"
#include "gl_fixture.h"
#include "render/scene.h"
#include "test_meshes.h"

namespace unfurl::render {
namespace {

using test::GlTestContext;
using test::make_plane;
using test::rgb_distance;

constexpr int kFbWidth = 320, kFbHeight = 240;  // the whole framebuffer
constexpr int kX = 70, kY = 30;                 // the region's bottom-left corner (GL, y up)
constexpr int kWidth = 200, kHeight = 160;      // the region's size
const Rgba8 kFill{255, 0, 255, 255};            // what the framebuffer holds before

// The views with HUD elements: split (two viewports, divider, labels), heat (legend at the right
// edge), pattern (scale bar at the bottom left, heat legend).
Scene region_scene(ViewMode mode, const MeshBuffers& flat, const MeshBuffers& catmull) {
  Scene s;
  s.mode = mode;
  s.flat = {PlacedMesh{&flat}};
  s.catmull = &catmull;
  s.camera.target = {50, 50, 0};
  s.camera.yaw = -std::numbers::pi / 2;
  s.camera.pitch = 1.0;
  s.camera.distance = 250;
  s.camera.scene_radius = 75;
  s.texture.square = 10.0;
  s.catmull_square = 0.1;
  s.heat.location = ScalarLocation::vertex;
  s.heat.title = "y";
  s.pattern_camera.center = {50, 50};
  s.pattern_camera.height = 140;
  s.pattern_heat = mode == ViewMode::pattern;
  s.background = {0.9f, 0.95f, 1.0f};
  return s;
}

void fill_framebuffer() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, kFbWidth, kFbHeight);
  glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

struct RegionCase {
  ViewMode mode;
  int samples;
};

class RenderRegion : public ::testing::TestWithParam<RegionCase> {};

// Tolerance. With MSAA both images come from the same multisampled framebuffer of the region's size:
// every pixel must match exactly. Without MSAA the geometry is rasterised at window coordinates
// shifted by whole pixels, and llvmpipe's interpolation rounds a few pixels one level differently
// (29 of 32000 in the split view, by 1): every channel within 2 levels, at most 1% of the pixels
// differing at all.
TEST_P(RenderRegion, RegionMatchesAnExactSizeTargetAndTheRestKeepsItsColour) {
  const RegionCase c = GetParam();
  GlTestContext gl(kFbWidth, kFbHeight, c.samples);
  TriMesh plane = make_plane(100, 100, 8, 8);
  MeshFields fields;
  fields.vertex_scalar = plane.V.col(1) / 100.0;
  TriMesh catmull = plane;
  catmull.UV /= 100.0;
  const MeshBuffers flat_mesh(plane, fields), catmull_mesh(catmull);
  const Scene s = region_scene(c.mode, flat_mesh, catmull_mesh);

  // Reference: a target of exactly the region's size at the origin.
  fill_framebuffer();
  render_scene(gl.renderer, s, RenderTarget{0, kWidth, kHeight});
  const Image reference = read_framebuffer(0, 0, 0, kWidth, kHeight);

  fill_framebuffer();
  render_scene(gl.renderer, s, RenderTarget{0, kWidth, kHeight, kX, kY});
  const Image whole = gl.context.read_pixels();  // top row first
  ASSERT_EQ(whole.width, kFbWidth);
  ASSERT_EQ(whole.height, kFbHeight);

  const int top = kFbHeight - (kY + kHeight);  // the region's first row in the top-down image
  long outside_changed = 0, inside_differ = 0, inside_not_background = 0;
  int largest = 0;
  for (int y = 0; y < kFbHeight; ++y) {
    for (int x = 0; x < kFbWidth; ++x) {
      const bool inside = x >= kX && x < kX + kWidth && y >= top && y < top + kHeight;
      const Rgba8 p = whole.at(x, y);
      if (!inside) {
        outside_changed += p != kFill;
      } else {
        const int d = rgb_distance(p, reference.at(x - kX, y - top));
        largest = std::max(largest, d);
        inside_differ += d > 0;
        inside_not_background += rgb_distance(p, test::to_rgba8(s.background)) > 30;
      }
    }
  }
  EXPECT_EQ(outside_changed, 0) << "pixels outside the region were drawn over";
  const int tolerance = c.samples > 1 ? 0 : 2;
  const long allowed = c.samples > 1 ? 0 : kWidth * kHeight / 100;
  EXPECT_LE(largest, tolerance) << "largest channel difference from the exact-size target";
  EXPECT_LE(inside_differ, allowed) << "pixels of the region that differ from the exact-size target";
  EXPECT_GT(inside_not_background, kWidth * kHeight / 10) << "the region shows (almost) nothing";
  if (::testing::Test::HasFailure()) {
    std::filesystem::create_directories(UNFURL_TEST_OUTPUT_DIR);
    write_png(whole, std::string(UNFURL_TEST_OUTPUT_DIR) + "/region_" + view_mode_name(c.mode) + "_" +
                         std::to_string(c.samples) + "_actual.png");
    write_png(reference, std::string(UNFURL_TEST_OUTPUT_DIR) + "/region_" + view_mode_name(c.mode) + "_" +
                             std::to_string(c.samples) + "_reference.png");
  }
}

INSTANTIATE_TEST_SUITE_P(Views, RenderRegion,
                         ::testing::Values(RegionCase{ViewMode::split, 4}, RegionCase{ViewMode::split, 0},
                                           RegionCase{ViewMode::heat, 4}, RegionCase{ViewMode::heat, 0},
                                           RegionCase{ViewMode::pattern, 4}, RegionCase{ViewMode::pattern, 0},
                                           RegionCase{ViewMode::flat, 4}),
                         [](const ::testing::TestParamInfo<RegionCase>& info) {
                           return std::string(view_mode_name(info.param.mode)) + "_msaa" +
                                  std::to_string(info.param.samples);
                         });

TEST(RenderRegionOrigin, NegativeOriginIsInvalidInput) {
  GlTestContext gl(16, 16);
  const MeshBuffers mesh(make_plane(10, 10, 1, 1));
  Scene s;
  s.flat = {PlacedMesh{&mesh}};
  EXPECT_THROW(render_scene(gl.renderer, s, RenderTarget{0, 8, 8, -1, 0}), InvalidInput);
  EXPECT_THROW(render_scene(gl.renderer, s, RenderTarget{0, 8, 8, 0, -2}), InvalidInput);
}

}  // namespace
}  // namespace unfurl::render
