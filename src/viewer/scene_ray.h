#pragma once
/// The camera ray through a window position of the scene's 3D view (either half of the split view),
/// shared by every pick: isoparametrics, mesh vertices and the curve tool's surface points.
#include <optional>

#include "layout.h"
#include "picking.h"
#include "render/scene.h"

namespace unfurl::viewer {

/// The ray from scene.camera through window position (x, y) (window units, top-left origin) of the 3D
/// view that `rect` (the scene's window rectangle) shows it in: the whole rectangle, or the half it
/// falls in for the split view. nullopt outside `rect`, in the pattern view or for an empty rectangle.
std::optional<Ray> scene_ray(const render::Scene& scene, double x, double y, const WindowRect& rect);

}  // namespace unfurl::viewer
