#pragma once
/// The pairs of boxes of a list that meet: the broad phase of the overlap checks between pieces
/// (check_flattening.h, the pattern's cut lines), so that n pieces laid apart cost a sort and a sweep
/// rather than n^2 / 2 exact tests.
#include <Eigen/Geometry>
#include <utility>
#include <vector>

namespace unfurl {

/// Every pair (i, j), i < j, in lexicographic order, of non-empty boxes whose closed intersection is
/// not empty (touching boxes included: the same pairs as !boxes[i].intersection(boxes[j]).isEmpty()).
/// A sweep along x over the boxes sorted by their lower x: O(n log n + pairs) for boxes spread out.
std::vector<std::pair<int, int>> overlapping_boxes(const std::vector<Eigen::AlignedBox2d>& boxes);

}  // namespace unfurl
