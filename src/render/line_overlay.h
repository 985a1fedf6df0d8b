#pragma once
/// Extra 3D lines drawn over the surface in the 3D views, each in its own colour and width: the
/// viewer's curve being drawn, a piece's initial curve and parallels, the isolines of a field.
#include <Eigen/Core>

#include "render/line_buffers.h"

namespace unfurl::render {

/// One set of segments (not owned) with its colour and width in pixels, drawn after the seams and
/// the highlight, in the order of Scene::overlays.
struct LineOverlay {
  const LineBuffers* lines = nullptr;
  Eigen::Vector3f color{0.0f, 0.0f, 0.0f};
  float width = 2.0f;
};

}  // namespace unfurl::render
