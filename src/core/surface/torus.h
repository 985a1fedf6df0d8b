#pragma once
/// Torus about the z axis: r = R + rho cos(v), z = rho sin(v), u, v in [0, 2 pi) (periodic in both).
/// K = cos(v) / (rho (R + rho cos v)): elliptic outside, hyperbolic inside, parabolic on the top
/// and bottom circles.
#include "core/surface/revolution_surface.h"

namespace unfurl {

struct TorusParams {
  double radius = 60;  ///< R, distance from the axis to the tube centre, mm
  double tube = 20;    ///< rho, tube radius, mm (< R)
};

SurfacePtr make_torus(const TorusParams& p = {});

}  // namespace unfurl
