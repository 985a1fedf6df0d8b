#pragma once
/// The pattern as SVG at true scale: width and height in millimetres, one user unit per millimetre.
#include <string>

#include "core/pattern/draw_pattern.h"

namespace unfurl {

/// SVG bytes of `p` (cairo's SVG surface) on one page of p.bounds' size in mm. Throws IoError if cairo
/// fails.
std::string pattern_svg(const Pattern& p, const DrawOptions& opts = {});

}  // namespace unfurl
