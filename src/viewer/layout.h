#pragma once
/// Where the viewer's parts go in its window: the fixed sidebar of panels on the left (full height)
/// and the scene in the rest. Window units (what GLFW's cursor and ImGui use, top-left origin) and
/// framebuffer pixels (what GL draws, bottom-left origin) differ on high-DPI screens; both are kept.
#include "render/gl_context.h"

namespace unfurl::viewer {

/// A rectangle in window units, top-left corner (x, y), y down.
struct WindowRect {
  double x = 0.0;
  double y = 0.0;
  double width = 1.0;
  double height = 1.0;
  bool contains(double px, double py) const { return px >= x && px < x + width && py >= y && py < y + height; }
  double aspect() const { return width / (height > 0.0 ? height : 1.0); }
};

struct ViewerLayout {
  double sidebar_width = 0.0;  ///< window units; 0 without panels
  WindowRect scene;            ///< where the scene is, in window units
  /// The scene in framebuffer pixels, as render_scene's target (framebuffer 0); width or height 0
  /// when the window is minimised.
  render::RenderTarget target;
};

/// Preferred sidebar width at content scale 1, in window units.
inline constexpr double kSidebarWidth = 360.0;

/// The layout of a window of win_w x win_h units with a framebuffer of fb_w x fb_h pixels: with
/// `panels`, a sidebar of kSidebarWidth * content_scale units (at most half the window) on the left
/// and the scene right of it; without, the scene fills the window. The scene's pixel rectangle is the
/// window rectangle scaled by fb / win, rounded to whole pixels.
ViewerLayout viewer_layout(int win_w, int win_h, int fb_w, int fb_h, double content_scale, bool panels);

}  // namespace unfurl::viewer
