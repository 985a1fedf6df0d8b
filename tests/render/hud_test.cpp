#include "render/hud.h"

#include <gtest/gtest.h>

#include "gl_fixture.h"
#include "render/hud_font.h"

namespace unfurl::render {
namespace {

TEST(Hud, DefaultSquareGivesAboutTwelveSquaresAcrossAnySize) {
  EXPECT_DOUBLE_EQ(default_square(270.0), 20.0);  // the shoe last: 13.5 squares
  EXPECT_DOUBLE_EQ(default_square(115.0), 5.0);   // the cone
  EXPECT_DOUBLE_EQ(default_square(10.0), 0.5);    // a 10 mm part: 20 squares, not a blank 10 mm one
  for (double extent : {0.01, 3.0, 77.0, 4000.0}) {
    const double n = extent / default_square(extent);
    EXPECT_GE(n, 12.0) << extent;
    EXPECT_LE(n, 12.0 * 5.0 / 2.0 + 1e-9) << extent;  // the nice-length steps are at most 2.5x
  }
  EXPECT_DOUBLE_EQ(default_square(0.0), 1.0);
}

TEST(Hud, NiceLengthIsTheLongestOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_length(25.0), 20.0);
  EXPECT_DOUBLE_EQ(nice_length(7.0), 5.0);
  EXPECT_DOUBLE_EQ(nice_length(1.0), 1.0);
  EXPECT_DOUBLE_EQ(nice_length(0.3), 0.2);
  EXPECT_DOUBLE_EQ(nice_length(999.0), 500.0);
  EXPECT_DOUBLE_EQ(nice_length(0.0), 0.0);
  EXPECT_DOUBLE_EQ(nice_length(-4.0), 0.0);
}

TEST(Hud, ScaleBarLabelsAreWholeMillimetresFromAMetreUp) {
  EXPECT_EQ(scale_bar_label(0.5), "0.5 mm");
  EXPECT_EQ(scale_bar_label(100.0), "100 mm");
  EXPECT_EQ(scale_bar_label(500.0), "500 mm");
  EXPECT_EQ(scale_bar_label(2000.0), "2000 mm");  // not "2e+03 mm"
  EXPECT_EQ(scale_bar_label(50000.0), "50000 mm");
}

TEST(Hud, NumbersHaveThreeSignificantDigits) {
  EXPECT_EQ(format_number(0.25), "0.25");
  EXPECT_EQ(format_number(-1.5), "-1.5");
  EXPECT_EQ(format_number(1e-17), "0");
  EXPECT_EQ(format_number(20.0), "20");
  EXPECT_EQ(format_number(12345.0), "1.23e+04");
}

// Whether the pixel with centre (x + 0.5, y + 0.5) is inked by `text` drawn at the origin.
bool text_pixel(std::string_view text, int scale, int x, int y) {
  for (const GlyphRect& r : text_rects(text, scale)) {
    if (x + 0.5f > r.x && x + 0.5f < r.x + r.w && y + 0.5f > r.y && y + 0.5f < r.y + r.h) return true;
  }
  return false;
}

TEST(HudFont, GlyphsHaveTheExpectedShapes) {
  // '1' has its stem in the middle column, full height; '-' is one row in the middle; ' ' is empty.
  for (int y = 0; y < kGlyphHeight; ++y) EXPECT_TRUE(text_pixel("1", 1, 2, y)) << y;
  for (int x = 0; x < 6; ++x) {
    for (int y = 0; y < kGlyphHeight + kGlyphDescent; ++y) {
      EXPECT_EQ(text_pixel("-", 1, x, y), y == 3 && x < 4) << x << "," << y;
      EXPECT_FALSE(text_pixel(" ", 1, x, y));
    }
  }
  // Capitals fill the 7 rows from the top, g descends below them; unknown characters are '?'.
  bool a_top = false, a_below = false, g_below = false;
  for (int x = 0; x < 6; ++x) {
    a_top |= text_pixel("A", 1, x, 0);
    for (int y = kGlyphHeight; y < kGlyphHeight + kGlyphDescent + 2; ++y) a_below |= text_pixel("A", 1, x, y);
    g_below |= text_pixel("g", 1, x, kGlyphHeight + kGlyphDescent - 1);
  }
  EXPECT_TRUE(a_top);
  EXPECT_FALSE(a_below);
  EXPECT_TRUE(g_below);
  const auto unknown = text_rects("\x01", 1), question = text_rects("?", 1);
  ASSERT_EQ(unknown.size(), question.size());
  for (std::size_t i = 0; i < unknown.size(); ++i) {
    EXPECT_EQ(unknown[i].x, question[i].x);
    EXPECT_EQ(unknown[i].y, question[i].y);
    EXPECT_EQ(unknown[i].w, question[i].w);
    EXPECT_EQ(unknown[i].h, question[i].h);
  }
  // Advances 6 ('1', '0', ' ') and 7 ('m'), plus the last 'm' (5 wide).
  EXPECT_EQ(text_width("10 mm", 1), 30);
  EXPECT_EQ(text_width("10 mm", 2), 60);
  EXPECT_EQ(text_width("", 3), 0);
  EXPECT_EQ(text_width("   ", 1), 0);
}

// The HUD pipeline draws each font pixel exactly where the font data has it, upright.
TEST(HudRenderer, TextPixelsMatchTheFontData) {
  test::GlTestContext gl(64, 32, 0);
  HudBatch batch;
  batch.text(4, 6, "2G", 2, Eigen::Vector4f(0, 0, 0, 1));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, 64, 32);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  gl.renderer.hud().draw(batch, gl.renderer.colormap(ColormapKind::viridis), 64, 32);
  const Image image = gl.context.read_pixels();
  int mismatches = 0, inked = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool expected = text_pixel("2G", 2, x - 4, y - 6);
      const bool dark = image.at(x, y)[0] < 128;
      if (dark != expected) ++mismatches;
      inked += expected;
    }
  }
  EXPECT_GT(inked, 40);
  EXPECT_EQ(mismatches, 0);
}

TEST(Hud, ClippedSharesReadAsPercentages) {
  EXPECT_EQ(format_share(0.012), "1.2%");
  EXPECT_EQ(format_share(0.0005), "0.05%");
  EXPECT_EQ(format_share(0.25), "25%");
  EXPECT_EQ(format_share(1e-6), "<0.01%");
}

// A clipped legend says so: the clipped end's number gets ">" and a line under the bar the share.
TEST(Hud, ClippedLegendMarksItsEndAndSaysHowMuch) {
  LegendSpec spec;
  spec.min = 1.0;
  spec.max = 3.0;
  HudBatch plain, clipped;
  add_legend(plain, spec, 320, 240, Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  spec.above = 0.012;
  add_legend(clipped, spec, 320, 240, Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  HudBatch expected_extra;
  expected_extra.text(0, 0, ">", 1, Eigen::Vector4f::Ones());
  expected_extra.text(0, 0, "1.2% above", 1, Eigen::Vector4f::Ones());
  EXPECT_EQ(clipped.vertices().size(), plain.vertices().size() + expected_extra.vertices().size());
}

// A discrete legend has a swatch of the class colour per class, and no bar.
TEST(Hud, ClassLegendHasOneSwatchPerClass) {
  LegendSpec spec;
  spec.title = "point class";
  spec.classes = {{0.0, "hyperbolic"}, {0.5, "parabolic/planar"}, {1.0, "elliptic"}};
  HudBatch batch;
  add_legend(batch, spec, 320, 240, Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  const std::vector<float>& v = batch.vertices();
  std::vector<float> swatch_t;  // colour-map quads (mode 1), one t each
  for (std::size_t i = 0; i < v.size(); i += 6 * HudBatch::kFloatsPerVertex) {
    if (v[i + 8] > 0.5f) swatch_t.push_back(v[i + 2]);
  }
  EXPECT_EQ(swatch_t, (std::vector<float>{1.0f, 0.5f, 0.0f}));  // highest class on top
}

// The legend's colour bar shows the colour map bottom (t = 0) to top (t = 1).
TEST(HudRenderer, LegendBarRunsFromLowAtTheBottomToHighAtTheTop) {
  test::GlTestContext gl(200, 200, 0);
  HudBatch batch;
  LegendSpec spec;
  spec.ticks = 3;
  add_legend(batch, spec, 200, 200, Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, 200, 200);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  gl.renderer.hud().draw(batch, gl.renderer.colormap(ColormapKind::turbo), 200, 200);
  const Image image = gl.context.read_pixels();
  // The bar is the column of coloured (neither white nor black) pixels; sample its top, middle, bottom.
  int bar_x = -1;
  for (int x = 199; x >= 100 && bar_x < 0; --x) {
    const Rgba8 p = image.at(x, 100);
    if (test::rgb_distance(p, {255, 255, 255, 255}) > 40 && test::rgb_distance(p, {0, 0, 0, 255}) > 40) bar_x = x - 2;
  }
  ASSERT_GE(bar_x, 100) << "no colour bar found";
  int top = -1, bottom = -1;
  for (int y = 0; y < 200; ++y) {
    const Rgba8 p = image.at(bar_x, y);
    if (test::rgb_distance(p, {255, 255, 255, 255}) > 40 && test::rgb_distance(p, {0, 0, 0, 255}) > 40) {
      if (top < 0) top = y;
      bottom = y;
    }
  }
  ASSERT_GT(bottom - top, 80) << "bar at least 80 px tall";
  const auto expect_colour = [&](int y, double t) {
    EXPECT_LE(test::rgb_distance(image.at(bar_x, y), test::to_rgba8(colormap_color(ColormapKind::turbo, t))), 3)
        << "y " << y << " t " << t;
  };
  const double h = bottom - top + 1;
  expect_colour(top, 1.0 - 0.5 / h);
  expect_colour(bottom, 0.5 / h);
  const int mid = (top + bottom) / 2;
  expect_colour(mid, 1.0 - (mid - top + 0.5) / h);
}

}  // namespace
}  // namespace unfurl::render
