#pragma once
/// Seams that can be sewn: every chart of a flattening re-solved so that each side of every seam (an
/// outline side of a chart whose surface edge is also on the outline of another chart, or of the same
/// chart elsewhere) has its 3D length, so that the two sides of a seam have equal flat lengths, equal
/// to the surface's, with equal arc lengths at every point along them (the notches of a pattern meet).
///
/// The re-solve is the as-rigid-as-possible energy of the chart's triangles (Liu et al. 2008, eq. 3;
/// mesh/arap.h) with one more term per seam side, a group of its own in the one local/global solver
/// (energy/local_global.h):
///
///   E(U) = sum_t sum_k cot(theta_k^t) |(u_a - u_b) - R_t (x_a - x_b)|^2
///        + W sum_{seam sides s} |(u_a - u_b) - R_s (l_s, 0)|^2,
///
/// l_s the side's 3D length and R_s its own rotation: the local step turns (l_s, 0) onto the side's
/// direction, so the second sum is W sum_s (|u_a - u_b| - l_s)^2, a penalty on the length alone that
/// leaves the seam free to bend (boundary-first flattening prescribes boundary lengths the same way,
/// Sawhney and Crane 2017, but exactly and conformally). W is `weight` times the mean |cot| of the
/// chart. It starts from the method's own flat coordinates, so a flattening whose seams already have
/// their 3D lengths and whose triangles are isometric (a developable surface) is its fixed point.
/// A re-solved chart that has more flipped or degenerate triangles or outline crossings than the
/// method's (check_flattening.h) is not used: the method's chart is kept, and the report says so.
#include "core/flatten/flattening.h"

namespace unfurl {

/// The registry's --match-seams (every method that makes pieces, catmull aside) and its tunables.
struct SeamMatchOptions {
  bool match = false;              ///< re-solve the charts (flatten_grid, flatten_mesh, flatten_cut, last regions)
  double weight = 1e4;             ///< W over the chart's mean |cot| weight
  int max_iterations = 3000;       ///< local/global iterations at most per chart
  double energy_tolerance = 1e-9;  ///< stop when E falls by less than this share
};

/// `f` with every chart that has a seam side re-solved as above, the charts laid out again
/// (layout_charts: no overlap) and reassembled; seam_match says what changed (seams and distortion
/// before and after, charts kept). Charts without a seam side keep their flat coordinates. Throws
/// InvalidInput when f's flat coordinates are not lengths (uv_scale_is_physical false).
Flattening match_seams(const Flattening& f, const SeamMatchOptions& opts = {});

}  // namespace unfurl
