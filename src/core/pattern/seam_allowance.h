#pragma once
/// The cut line of a piece: its outline offset outward by the seam allowance (the sewing line stays
/// the outline), with mitred corners bounded at `miter_limit` times the width (Clipper's polygon
/// offset, Vatti clipping underneath), holes offset into themselves.
#include <vector>

#include "core/pattern/piece_outline.h"

namespace unfurl {

struct AllowanceOptions {
  double width_mm = 0;     ///< seam allowance; 0: the cut line is the outline
  double miter_limit = 2;  ///< a corner reaches at most this many widths from the outline, then is squared
};

/// Closed polygons (mm, layout frame) of the cut line of a piece with outline `loops`: the union of
/// the offset outer loop minus the offset holes, counter-clockwise outers and clockwise holes. The
/// outline's points themselves when the width is 0. Throws InvalidInput for a negative width or a
/// miter limit below 1.
std::vector<MatrixX2d> seam_allowance(const std::vector<OutlineLoop>& loops, const AllowanceOptions& opts = {});

}  // namespace unfurl
