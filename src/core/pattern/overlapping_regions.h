#pragma once
/// Which regions of a list overlap one another: the pattern's check that its cut lines can be cut
/// as laid out, without testing every pair with Clipper.
#include <utility>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The pairs (a, b), a < b, in lexicographic order, of regions whose intersection has an area over
/// `min_area_mm2` (intersection_area of clipper_paths.h; each region a list of closed polygons in
/// mm). The same pairs as intersecting every pair; only pairs whose bounding boxes (widened by
/// Clipper's rounding) meet are intersected (overlapping_boxes.h), so n pieces laid apart cost
/// O(n log n) rather than n^2 / 2 polygon intersections.
std::vector<std::pair<int, int>> overlapping_regions(const std::vector<std::vector<MatrixX2d>>& regions,
                                                     double min_area_mm2 = 1e-6);

}  // namespace unfurl
