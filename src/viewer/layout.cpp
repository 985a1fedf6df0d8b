#include "layout.h"

#include <algorithm>
#include <cmath>

namespace unfurl::viewer {

ViewerLayout viewer_layout(int win_w, int win_h, int fb_w, int fb_h, double content_scale, bool panels) {
  ViewerLayout l;
  const double ww = std::max(win_w, 0), wh = std::max(win_h, 0);
  l.sidebar_width = panels ? std::min(kSidebarWidth * std::max(content_scale, 1.0), std::floor(0.5 * ww)) : 0.0;
  l.scene = WindowRect{l.sidebar_width, 0.0, std::max(ww - l.sidebar_width, 0.0), wh};
  const double sx = ww > 0 ? fb_w / ww : 1.0;
  const int x0 = std::clamp(static_cast<int>(std::lround(l.sidebar_width * sx)), 0, std::max(fb_w, 0));
  l.target = render::RenderTarget{0, std::max(fb_w - x0, 0), std::max(fb_h, 0), x0, 0};
  return l;
}

}  // namespace unfurl::viewer
