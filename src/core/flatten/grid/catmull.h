#pragma once
/// Catmull's mapping: the parameter rectangle [u0,u1] x [v0,v1] stretched linearly onto the texture
/// rectangle, the baseline of Bennis et al. 1991 (section 1, [8]) that every other method is
/// judged against. It preserves neither distances nor angles.
#include "core/flatten/flattening.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

struct CatmullOptions {
  /// true: scale the rectangle to millimetres, width = mean length of the curves C_.j (v = const),
  /// height = mean length of the curves C_i. (u = const), so checker squares compare in size with
  /// the other methods. false: the unit square (u, v normalised to [0, 1]).
  bool physical_scale = true;
};

/// Texture coordinates of every grid point, #nu*nv x 2, row k = i * nv + j.
MatrixX2d catmull_uv(const SampledGrid& g, const CatmullOptions& opts = {});

/// The grid as one piece with Catmull's coordinates.
Flattening flatten_catmull(const SampledGrid& g, const CatmullOptions& opts = {});

}  // namespace unfurl
