#pragma once
/// The seams of a pattern: where two pieces (or one piece with itself, across a cut) meet on the
/// surface and must be sewn back together. Each seam is a run of outline points that two outline
/// loops share (the same surface vertices), matched point by point, with its flat length on each
/// side and its length on the surface: the lengths a pattern maker checks before sewing.
#include <vector>

#include "core/pattern/piece_outline.h"

namespace unfurl {

/// One side of a seam: a run of consecutive points of one outline loop.
struct SeamSide {
  int piece = 0;             ///< chart index
  int loop = 0;              ///< loop index in that piece's outline
  std::vector<int> points;   ///< indices into the loop, in the seam's order (#points = #seam points)
  double flat_length = 0;    ///< mm, along the placed flat points
};

struct PatternSeam {
  SeamSide side[2];          ///< point k of side 0 and point k of side 1 are the same surface vertex
  double length_3d = 0;      ///< mm, along the surface
  bool closed = false;       ///< the seam is a whole loop (its last point is its first)
};

/// The seams between the outline loops `outlines[piece][loop]` (piece_outline of each chart): every
/// maximal run of loop sides whose two surface vertices are also the ends of a side of another loop
/// (or of the same loop, elsewhere). The surface's own boundary (a side on one loop only) is no seam.
/// Seams in the order of their first side (piece, loop, point). O(total outline points log).
std::vector<PatternSeam> pattern_seams(const std::vector<std::vector<OutlineLoop>>& outlines);

/// Flat length along points `idx` of `loop` (mm).
double polyline_length(const OutlineLoop& loop, const std::vector<int>& idx);

}  // namespace unfurl
