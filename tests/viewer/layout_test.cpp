#include "layout.h"

#include <gtest/gtest.h>

namespace unfurl::viewer {
namespace {

TEST(ViewerLayout, SidebarOnTheLeftSceneInTheRest) {
  const ViewerLayout l = viewer_layout(1280, 800, 1280, 800, 1.0, true);
  EXPECT_EQ(l.sidebar_width, kSidebarWidth);
  EXPECT_EQ(l.scene.x, 360.0);
  EXPECT_EQ(l.scene.width, 920.0);
  EXPECT_EQ(l.scene.height, 800.0);
  EXPECT_EQ(l.target.x, 360);
  EXPECT_EQ(l.target.y, 0);
  EXPECT_EQ(l.target.width, 920);
  EXPECT_EQ(l.target.height, 800);
  EXPECT_FALSE(l.scene.contains(359.5, 400));  // the sidebar
  EXPECT_TRUE(l.scene.contains(360, 400));
  EXPECT_TRUE(l.scene.contains(1279.5, 799.5));
  EXPECT_FALSE(l.scene.contains(1280, 400));
}

TEST(ViewerLayout, HiddenPanelsGiveTheWholeWindowToTheScene) {
  const ViewerLayout l = viewer_layout(1000, 600, 1000, 600, 1.0, false);
  EXPECT_EQ(l.sidebar_width, 0.0);
  EXPECT_EQ(l.scene.x, 0.0);
  EXPECT_EQ(l.scene.width, 1000.0);
  EXPECT_EQ(l.target.x, 0);
  EXPECT_EQ(l.target.width, 1000);
  EXPECT_EQ(l.target.height, 600);
}

TEST(ViewerLayout, HighDpiScalesTheSidebarAndMapsToFramebufferPixels) {
  // Content scale 2: a 1200 x 700 unit window with a 2400 x 1400 pixel framebuffer.
  const ViewerLayout l = viewer_layout(1200, 700, 2400, 1400, 2.0, true);
  EXPECT_EQ(l.sidebar_width, 600.0);  // 360 * 2 would be 720 > half the window
  EXPECT_EQ(l.scene.width, 600.0);
  EXPECT_EQ(l.target.x, 1200);
  EXPECT_EQ(l.target.width, 1200);
  EXPECT_EQ(l.target.height, 1400);
  const ViewerLayout wide = viewer_layout(2000, 1000, 4000, 2000, 2.0, true);
  EXPECT_EQ(wide.sidebar_width, 720.0);
  EXPECT_EQ(wide.target.x, 1440);
  EXPECT_EQ(wide.target.width, 2560);
}

TEST(ViewerLayout, NarrowOrMinimisedWindows) {
  const ViewerLayout narrow = viewer_layout(500, 400, 500, 400, 1.0, true);
  EXPECT_EQ(narrow.sidebar_width, 250.0);  // at most half the window
  EXPECT_EQ(narrow.target.width, 250);
  const ViewerLayout none = viewer_layout(0, 0, 0, 0, 1.0, true);
  EXPECT_EQ(none.target.width, 0);
  EXPECT_EQ(none.target.height, 0);
}

}  // namespace
}  // namespace unfurl::viewer
