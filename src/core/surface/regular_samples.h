#pragma once
/// Refusing a domain where a surface is singular, before it is sampled: the Bennis domain needs
/// x_u x x_v != 0 (Bennis et al. 1991, section 2: isoparametrics nowhere tangent, no point where a
/// parameter line collapses) and finite derivatives to second order, which every curvature and
/// every grid method divide by.
#include <optional>
#include <string>

#include "core/surface/parametric_surface.h"

namespace unfurl {

/// The first sample of the nu x nv grid of sample_grid (row by row) where the surface is not regular.
struct SingularSample {
  int i = 0, j = 0;
  double u = 0, v = 0;
  std::string reason;  ///< "x_u x x_v = 0 (the normal vanishes)", "x_uv is not finite", ...
};

/// The first singular sample, or nullopt: a non-finite x or derivative (x_u ... x_vv), a vanishing
/// x_u or x_v (at most 1e-10 of its largest length on a 17 x 17 sampling of the domain: a pole, an
/// apex), or x_u and x_v parallel (|x_u x x_v| <= 1e-10 |x_u| |x_v|).
std::optional<SingularSample> first_singular_sample(const ParametricSurface& s, int nu, int nv);

/// Throws InvalidInput "<name>: singular at u=.., v=.. (sample i, j): <reason>; choose a domain
/// without it" for the first singular sample.
void require_regular_samples(const ParametricSurface& s, int nu, int nv);

}  // namespace unfurl
