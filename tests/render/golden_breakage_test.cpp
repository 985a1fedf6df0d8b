// The golden comparison catches a broken picture: the golden scenes, damaged the way a bug would
// damage them (a seam drawn 30% short, one digit of a legend changed), fail against their goldens
// under the tolerances the golden tests use.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <set>
#include <utility>

#include "gl_fixture.h"
#include "golden.h"
#include "render/hud_font.h"
#include "render/scene.h"
#include "test_meshes.h"

namespace unfurl::render {
namespace {

#define SKIP_UNLESS_GOLDEN_RENDERER()                      \
  do {                                                     \
    const std::string reason = test::golden_skip_reason(); \
    if (!reason.empty()) GTEST_SKIP() << reason;           \
  } while (0)

Image golden_image(const std::string& name) {
  return read_png(std::string(UNFURL_SOURCE_DIR) + "/tests/golden/" + name + ".png");
}

// The first `share` of a polyline given as consecutive segments, by length.
std::vector<Segment3> shortened(const std::vector<Segment3>& segments, double share) {
  double total = 0;
  for (const Segment3& s : segments) total += (s[1] - s[0]).norm();
  std::vector<Segment3> out;
  double left = share * total;
  for (const Segment3& s : segments) {
    const double len = (s[1] - s[0]).norm();
    if (left <= 0) break;
    out.push_back(len <= left ? s : Segment3{s[0], s[0] + (s[1] - s[0]) * (left / len)});
    left -= len;
  }
  return out;
}

// The pixels of `text` at scale 1, from its top-left corner.
std::set<std::pair<int, int>> glyph_pixels(const std::string& text) {
  std::set<std::pair<int, int>> px;
  for (const GlyphRect& r : text_rects(text, 1))
    for (int y = int(r.y); y < int(r.y + r.h); ++y)
      for (int x = int(r.x); x < int(r.x + r.w); ++x) px.insert({x, y});
  return px;
}

bool is_ink(const Rgba8& p) { return p[0] < 60 && p[1] < 60 && p[2] < 60; }

// The first place (scanning rows from the top) in columns [x0, width) where every pixel of `glyph`
// is ink and the pixels around it are not; {-1, -1} if none.
std::pair<int, int> find_glyph(const Image& image, const std::set<std::pair<int, int>>& glyph, int x0) {
  for (int y = 1; y + kGlyphHeight + 1 < image.height; ++y)
    for (int x = x0; x + 6 < image.width; ++x) {
      bool all = true;
      for (const auto& [gx, gy] : glyph) all = all && is_ink(image.at(x + gx, y + gy));
      if (all && !is_ink(image.at(x - 1, y)) && !is_ink(image.at(x, y - 1))) return {x, y};
    }
  return {-1, -1};
}

TEST(GoldenBreakage, ASeamDrawnThirtyPercentShortFails) {
  test::GlTestContext gl(256, 256);
  SKIP_UNLESS_GOLDEN_RENDERER();
  // The scene of Golden.SphereWithCatmullCheckerAndSeam, with the seam cut to 70% of its length.
  const MeshBuffers sphere(test::make_uv_sphere(50.0, 48, 24));
  const LineBuffers seam(shortened(test::uv_sphere_seam(50.0, 24), 0.7));
  Scene s;
  s.mode = ViewMode::catmull;
  s.catmull = &sphere;
  s.seams = &seam;
  s.camera = OrbitCamera::framing(sphere.bounds(), 1.0, 0.35, 0.4);
  s.camera.zoom(0.7);
  s.catmull_square = 1.0 / 16.0;
  s.background = {0.97f, 0.97f, 0.97f};
  const Image broken = render_to_image(gl.context, gl.renderer, s);
  const test::GoldenResult r = test::compare_images(broken, golden_image("sphere_catmull_checker"),
                                                    test::kShadedTolerance, test::test_output_dir("breakage/seam"));
  EXPECT_FALSE(r.passed) << r.message;
  const test::GoldenResult before =
      test::compare_images(broken, golden_image("sphere_catmull_checker"), test::GoldenTolerance{16, 0.005},
                           test::test_output_dir("breakage/seam_old"));
  std::cout << "[ breakage ] short seam: " << r.message
            << "; under the old tolerance (16, 0.5%): " << (before.passed ? "passed" : "failed") << "\n";
}

TEST(GoldenBreakage, ALegendDigitChangedFails) {
  const Image golden = golden_image("heat_sphere_legend");
  // Turn the "5" of the legend's "50" into a "6", as a wrong range or format would.
  const auto five = glyph_pixels("5"), six = glyph_pixels("6");
  const auto [x, y] = find_glyph(golden, five, golden.width / 2);
  ASSERT_GE(x, 0) << "no '5' in the legend of heat_sphere_legend.png";
  Image broken = golden;
  Rgba8 paper = golden.at(x, y);  // the panel behind the glyph: a pixel of its box no stroke covers
  for (int gy = 0; gy < kGlyphHeight; ++gy)
    for (int gx = 0; gx < 4; ++gx)
      if (!five.count({gx, gy}) && !six.count({gx, gy})) paper = golden.at(x + gx, y + gy);
  const Rgba8 ink = golden.at(x + five.begin()->first, y + five.begin()->second);
  int changed = 0;
  for (const auto& p : five)
    if (!six.count(p)) broken.set(x + p.first, y + p.second, paper), ++changed;
  for (const auto& p : six)
    if (!five.count(p)) broken.set(x + p.first, y + p.second, ink), ++changed;
  ASSERT_GT(changed, 0);
  const test::GoldenResult r =
      test::compare_images(broken, golden, test::kShadedTolerance, test::test_output_dir("breakage/digit"));
  EXPECT_FALSE(r.passed) << r.message;
  std::cout << "[ breakage ] 5 -> 6 in the legend (" << changed << " pixels): " << r.message << "\n";
}

// Any one digit changed into another changes more pixels than a tolerance lets through on the
// legend golden (320 x 240), so the test above holds for every digit, not only 5 -> 6.
TEST(GoldenBreakage, EveryDigitDiffersFromEveryOtherByMorePixelsThanAllowed) {
  const double allowed = test::kShadedTolerance.max_fraction * 320 * 240;
  int fewest = 1 << 30;
  for (char a = '0'; a <= '9'; ++a)
    for (char b = a + 1; b <= '9'; ++b) {
      const auto pa = glyph_pixels(std::string(1, a)), pb = glyph_pixels(std::string(1, b));
      int differ = 0;
      for (const auto& p : pa) differ += pb.count(p) ? 0 : 1;
      for (const auto& p : pb) differ += pa.count(p) ? 0 : 1;
      fewest = std::min(fewest, differ);
    }
  EXPECT_GT(fewest, allowed) << "two digits differ by only " << fewest << " pixels";
  std::cout << "[ breakage ] two digits differ by at least " << fewest << " pixels; allowed " << allowed << "\n";
}

}  // namespace
}  // namespace unfurl::render
