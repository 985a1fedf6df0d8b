#pragma once
/// The built-in demo: a conical lampshade (a cone frustum), whose Catmull parameter UVs distort the
/// checkerboard and whose exact development (a cone unrolls isometrically onto an annular sector)
/// keeps every square square.
#include "mesh_pair.h"

namespace unfurl::viewer {

/// Cone frustum around +z with half-angle `half_angle` (radians), slant distances from the apex in
/// [slant_min, slant_max] mm, n_around x n_up quads, cut along the generator at angle 0 (the seam).
/// Catmull UVs: (theta / 2 pi, (s - slant_min) / (slant_max - slant_min)). Flat UVs: the development
/// (s cos(theta sin a), s sin(theta sin a)) in mm.
MeshPair make_demo_cone(double half_angle = 0.45, double slant_min = 60.0, double slant_max = 160.0, int n_around = 72,
                        int n_up = 16);

}  // namespace unfurl::viewer
