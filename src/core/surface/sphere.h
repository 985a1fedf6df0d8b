#pragma once
/// Sphere of radius R and the hemisphere of the first seed, as revolution surfaces with the profile
/// r = R cos(v), z = R sin(v): u is the longitude, v the latitude (C_i. meridians, C_.j parallels).
/// The hemisphere is the half bounded by two meridians, longitudes [-90, 90] degrees, whose
/// revolution development is Sanson's projection (Bennis et al. 1991, Fig. 2).
/// Latitudes span [-max_latitude, max_latitude]; at 90 degrees a row of samples meets each pole.
/// K = 1/R^2 everywhere.
#include "core/surface/revolution_surface.h"

namespace unfurl {

struct SphereParams {
  double radius = 50;          ///< R, mm
  double max_latitude_deg = 90;///< latitude range [-max, max], degrees, in (0, 90]
};

/// The whole sphere: longitudes [0, 360) (periodic in u).
SurfacePtr make_sphere(const SphereParams& p = {});
/// The hemisphere: longitudes [-90, 90] degrees.
SurfacePtr make_hemisphere(const SphereParams& p = {});

}  // namespace unfurl
