#pragma once
/// Right circular cone with its apex at (0, 0, H) and half-angle alpha: a revolution surface with
/// the profile r = t sin(alpha), z = H - t cos(alpha), t the distance from the apex along a
/// generatrix (C_i. are generatrices, C_.j circles). t runs from t_min = apex_cut * slant to the
/// slant length H / cos(alpha), so the apex singularity is never sampled. Its exact development is
/// a disc sector of radius slant and angle 2 pi sin(alpha) (Bennis et al. 1991, Fig. 8).
#include "core/surface/revolution_surface.h"

namespace unfurl {

struct ConeParams {
  double height = 100;        ///< H, mm (apex to base plane)
  double half_angle_deg = 30; ///< alpha, degrees, in (0, 90)
  double apex_cut = 0.1;      ///< fraction of the slant length cut off at the apex, in (0, 1)
  double sweep_deg = 360;     ///< angular extent, degrees
};

/// Slant length H / cos(alpha) of the cone, mm.
double cone_slant(const ConeParams& p);

/// Throws InvalidInput for out-of-range parameters.
SurfacePtr make_cone(const ConeParams& p = {});

}  // namespace unfurl
