#pragma once
/// Notches: the matching marks cut into both sides of a seam so that the sewer joins the points that
/// were one point on the surface. They are placed at equal steps of the seam's surface arc length
/// (its two ends included) and found on each side at the same place of the same surface edge, so that
/// notch k of one side meets notch k of the other when sewn.
#include <Eigen/Core>
#include <vector>

#include "core/pattern/pattern_seams.h"

namespace unfurl {

/// The notches of one seam, for each of its two sides.
struct SeamNotches {
  std::vector<Eigen::Vector2d> at[2];      ///< placed flat points on the outline (mm)
  std::vector<Eigen::Vector2d> inward[2];  ///< unit normals into the piece at those points
  std::vector<double> arc[2];              ///< flat arc length of each notch from the side's first point (mm)
  std::vector<double> arc_3d;              ///< surface arc length of each notch (mm), the same on both sides
};

/// Notches of `seam` at surface arc lengths k L / n, k = 0..n (n = max(1, round(L / spacing)), L its
/// surface length; a closed seam omits k = n, which is k = 0), located on each side by the surface
/// edge and the fraction of it they fall on. `outlines` as for pattern_seams. Throws InvalidInput for a
/// spacing that is not positive.
SeamNotches seam_notches(const PatternSeam& seam, const std::vector<std::vector<OutlineLoop>>& outlines,
                         double spacing_mm);

}  // namespace unfurl
