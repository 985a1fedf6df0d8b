#include "render/colormap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace unfurl::render {
namespace {

Eigen::Vector3f rgb(int r, int g, int b) { return Eigen::Vector3f(r, g, b) / 255.0f; }

TEST(Colormap, EndsAreThePublishedColours) {
  // viridis #440154 .. #fde725, turbo #30123b .. #7a0403, RdBu #053061 .. #67001f.
  EXPECT_TRUE(colormap_color(ColormapKind::viridis, 0.0).isApprox(rgb(0x44, 0x01, 0x54)));
  EXPECT_TRUE(colormap_color(ColormapKind::viridis, 1.0).isApprox(rgb(0xfd, 0xe7, 0x25)));
  EXPECT_TRUE(colormap_color(ColormapKind::turbo, 0.0).isApprox(rgb(0x30, 0x12, 0x3b)));
  EXPECT_TRUE(colormap_color(ColormapKind::turbo, 1.0).isApprox(rgb(0x7a, 0x04, 0x03)));
  EXPECT_TRUE(colormap_color(ColormapKind::diverging, 0.0).isApprox(rgb(0x05, 0x30, 0x61)));
  EXPECT_TRUE(colormap_color(ColormapKind::diverging, 1.0).isApprox(rgb(0x67, 0x00, 0x1f)));
  // The diverging map is neutral in the middle.
  const Eigen::Vector3f mid = colormap_color(ColormapKind::diverging, 0.5);
  EXPECT_NEAR(mid.x(), mid.y(), 1e-6);
  EXPECT_NEAR(mid.y(), mid.z(), 1e-6);
}

TEST(Colormap, ViridisLightnessIncreasesMonotonically) {
  float previous = -1.0f;
  for (int i = 0; i <= 100; ++i) {
    const Eigen::Vector3f c = colormap_color(ColormapKind::viridis, i / 100.0);
    const float luma = 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z();
    EXPECT_GT(luma, previous) << "t = " << i / 100.0;
    previous = luma;
  }
}

TEST(Colormap, InterpolatesLinearlyBetweenTableEntriesAndClamps) {
  const auto table = colormap_table(ColormapKind::turbo);
  const double n = static_cast<double>(table.size() - 1);
  const Eigen::Vector3f halfway = colormap_color(ColormapKind::turbo, 2.5 / n);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(halfway[k] * 255.0f, 0.5f * (table[2][k] + table[3][k]), 1e-3);
  EXPECT_TRUE(colormap_color(ColormapKind::turbo, -3.0).isApprox(colormap_color(ColormapKind::turbo, 0.0)));
  EXPECT_TRUE(colormap_color(ColormapKind::turbo, 7.0).isApprox(colormap_color(ColormapKind::turbo, 1.0)));
  EXPECT_TRUE(colormap_color(ColormapKind::turbo, std::numeric_limits<double>::quiet_NaN())
                  .isApprox(colormap_color(ColormapKind::turbo, 0.0)));
}

TEST(Colormap, NamesAreLowerCase) {
  EXPECT_EQ(colormap_name(ColormapKind::viridis), "viridis");
  EXPECT_EQ(colormap_name(ColormapKind::turbo), "turbo");
  EXPECT_EQ(colormap_name(ColormapKind::diverging), "diverging");
}

}  // namespace
}  // namespace unfurl::render
