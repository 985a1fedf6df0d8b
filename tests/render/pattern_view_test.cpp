// The pattern view with a sewing pattern's marks (issue 15, part 4): the shoe last's three pieces
// laid out with room for a 6 mm seam allowance, their grain lines, notches and cut lines drawn over
// them (Scene::pattern_overlays from core pattern_marks, in the colours of LineStyle, as the viewer
// draws them); a golden image, and the marks' colours where the marks are and nowhere without them.
#include <gtest/gtest.h>

#include <iostream>

#include "core/flatten/grid/last_regions.h"
#include "core/pattern/pattern_layout.h"
#include "core/pattern/pattern_marks.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"
#include "gl_fixture.h"
#include "golden.h"
#include "render/scene.h"

namespace unfurl::render {
namespace {

std::vector<Segment3> lifted(const std::vector<Segment2>& segs) {
  std::vector<Segment3> out;
  for (const Segment2& s : segs) out.push_back({Eigen::Vector3d(s[0].x(), s[0].y(), 0), Eigen::Vector3d(s[1].x(), s[1].y(), 0)});
  return out;
}

// Pixels within 40 levels of `c` (the lines' antialiased cores).
int pixels_near(const Image& img, const Eigen::Vector3f& c) {
  const Rgba8 want = test::to_rgba8(c);
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += test::rgb_distance(img.at(x, y), want) <= 40;
  return n;
}

TEST(FlatteningViews, ShoeLastPatternWithGrainLinesNotchesAndCutLines) {
  const int W = 480, H = 288;
  test::GlTestContext gl(W, H);
  const std::string skip = test::golden_skip_reason();
  const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), 61, 31);
  const PatternLayout laid = pattern_layout(flatten_last_regions(g, "geodesic"), {.allowance_mm = 6});
  const Pattern p = make_pattern(laid.flat, {.allowance_mm = 6, .notch_spacing_mm = 40});
  const PatternMarks marks = pattern_marks(p);
  ASSERT_EQ(p.pieces.size(), 3u);
  ASSERT_GE(marks.notches.size(), 12u);
  const TriMesh m = assembled_mesh(laid.flat);
  const MeshBuffers fl(m, {.vertex_scalar = {}, .face_scalar = {}, .piece = laid.flat.piece, .vertex_normal = {}});
  const LineBuffers grain(lifted(marks.grain)), notches(lifted(marks.notches)), cut(lifted(marks.cut));
  Scene s;
  s.mode = ViewMode::pattern;
  s.flat = {PlacedMesh{&fl}};
  s.texture.square = 10;
  Eigen::AlignedBox2d box;
  for (const Segment2& c : marks.cut) box.extend(c[0]);
  s.pattern_camera = frame_pattern(s, box, W, H, 0.04);
  const Image bare = render_to_image(gl.context, gl.renderer, s);
  s.pattern_overlays = {{&cut, s.lines.cut_color, s.lines.cut_width},
                        {&grain, s.lines.grain_color, s.lines.grain_width},
                        {&notches, s.lines.notch_color, s.lines.notch_width}};
  const Image img = render_to_image(gl.context, gl.renderer, s);
  // The marks' colours: none without the marks; with them, each grain line about its length in
  // pixels (three lines, 80% of each piece's extent) and each notch a few pixels.
  EXPECT_EQ(pixels_near(bare, s.lines.grain_color), 0);
  EXPECT_EQ(pixels_near(bare, s.lines.notch_color), 0);
  const double mm_per_px = s.pattern_camera.mm_per_pixel(H);
  double grain_px = 0;
  for (const PatternPiece& q : p.pieces) grain_px += (q.grain_to - q.grain_from).norm() / mm_per_px;
  EXPECT_GT(pixels_near(img, s.lines.grain_color), 0.8 * grain_px);
  EXPECT_GT(pixels_near(img, s.lines.notch_color), 2 * static_cast<int>(marks.notches.size()));
  if (!skip.empty()) GTEST_SKIP() << skip;
  const test::GoldenResult r = test::compare_to_golden(img, "shoe_last_pattern_marks", test::kFlatTolerance);
  EXPECT_TRUE(r.passed) << r.message;
  if (r.passed) std::cout << "[ golden   ] " << r.message << "\n";
}

}  // namespace
}  // namespace unfurl::render
