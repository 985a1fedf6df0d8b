#pragma once
/// Circular cylinder of radius R and height H about the z axis: a revolution surface with the
/// profile r = R, z = v, v in [0, H]; u in [0, sweep]. Developable: its development is a rectangle
/// sweep*R x H. K = 0, |H| = 1/(2R).
#include "core/surface/revolution_surface.h"

namespace unfurl {

struct CylinderParams {
  double radius = 50;     ///< R, mm
  double height = 120;    ///< H, mm
  double sweep_deg = 360; ///< angular extent, degrees (360 = closed, periodic in u)
};

/// Throws InvalidInput for non-positive or non-finite sizes, or a sweep outside (0, 360].
SurfacePtr make_cylinder(const CylinderParams& p = {});

}  // namespace unfurl
