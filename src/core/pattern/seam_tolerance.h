#pragma once
/// When a seam's two sides cannot be sewn as they are: the goal of matching seams (issue 15) is flat
/// lengths within 0.2 mm of each other and within 0.5% of the surface length.
#include "core/pattern/pattern_seams.h"

namespace unfurl {

struct SeamTolerance {
  double difference_mm = 0.2;  ///< most |flat A - flat B|
  double percent_3d = 0.5;     ///< most |flat - surface| of either side, percent of the surface length
};

/// Whether `s` misses the tolerance: its two flat lengths differ by more than tol.difference_mm, or
/// either differs from its surface length by more than tol.percent_3d percent of it.
bool seam_over_tolerance(const PatternSeam& s, const SeamTolerance& tol = {});

}  // namespace unfurl
