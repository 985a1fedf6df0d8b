#include "core/pattern/seam_tolerance.h"

#include <cmath>

namespace unfurl {

bool seam_over_tolerance(const PatternSeam& s, const SeamTolerance& tol) {
  const double a = s.side[0].flat_length, b = s.side[1].flat_length;
  const double limit_3d = tol.percent_3d / 100.0 * s.length_3d;
  return std::abs(a - b) > tol.difference_mm || std::abs(a - s.length_3d) > limit_3d ||
         std::abs(b - s.length_3d) > limit_3d;
}

}  // namespace unfurl
