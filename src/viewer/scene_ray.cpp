#include "scene_ray.h"

#include <cmath>

namespace unfurl::viewer {

std::optional<Ray> scene_ray(const render::Scene& scene, double x, double y, const WindowRect& rect) {
  const render::ViewMode mode = scene.mode;
  if (mode == render::ViewMode::pattern || rect.width <= 0 || rect.height <= 0 || !rect.contains(x, y))
    return std::nullopt;
  double vx = x - rect.x, vw = rect.width;
  const double vy = y - rect.y;
  if (mode == render::ViewMode::split) {
    const double half = std::floor(rect.width / 2.0);
    vw = vx < half ? half : rect.width - half;
    if (vx >= half) vx -= half;
  }
  return camera_ray(scene.camera, vx, vy, vw, rect.height);
}

}  // namespace unfurl::viewer
