#pragma once
/// The unit normal N = (x_u x x_v) / |x_u x x_v| (Azariadis and Sapidis 2005, section 2.1).
#include <Eigen/Core>

#include "core/surface/parametric_surface.h"

namespace unfurl {

/// (u,v) itself where x_u x x_v is not degenerate; otherwise the nearest point, stepping towards the
/// centre of the domain, where it is (a pole of a sphere, the closed toe of the last). Used so that
/// normals and curvatures at parametric singularities take their limit values instead of NaN.
Eigen::Vector2d regular_parameter(const ParametricSurface& s, double u, double v);

/// Unit normal at (u,v), oriented as x_u x x_v; at a parametric singularity the limit from inside
/// the domain (see regular_parameter). Never NaN for the built-in surfaces.
Eigen::Vector3d unit_normal(const ParametricSurface& s, double u, double v);

}  // namespace unfurl
