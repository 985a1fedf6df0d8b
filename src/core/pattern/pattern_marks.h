#pragma once
/// The marks of a pattern as plain segments in its layout (mm), for a view that draws lines rather
/// than through cairo (the viewer's pattern view): the same grain lines, notches and cut lines that
/// draw_pattern.h puts in the SVG, PDF and DXF files.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/pattern/pattern.h"

namespace unfurl {

/// A segment of the layout plane, two end points (mm).
using Segment2 = std::array<Eigen::Vector2d, 2>;

struct PatternMarks {
  std::vector<Segment2> grain;    ///< each piece's grain line and the two strokes of an arrow head at each end
  std::vector<Segment2> notches;  ///< each notch, from the cut line across the allowance to 3 mm inside the piece
  std::vector<Segment2> cut;      ///< the cut lines' sides when the pattern has an allowance (else empty)
};

/// The marks of `p` as draw_pattern draws them: the grain line from grain_from to grain_to with heads
/// 5 mm long and 2 mm to each side, each notch along its inward normal from allowance_mm outside the
/// outline to 3 mm inside, and with a positive allowance every side of every cut polygon.
PatternMarks pattern_marks(const Pattern& p);

}  // namespace unfurl
