#pragma once
/// The one drawing of a pattern that the SVG and PDF writers share (cairo), in millimetres.
#include <array>

#include "core/pattern/pattern.h"

typedef struct _cairo cairo_t;

namespace unfurl {

struct DrawOptions {
  /// Notches, grain lines, names, seam lengths and strokes; false draws only the pieces' fills and the
  /// check square (what a measurement of areas reads).
  bool annotations = true;
};

/// RGB in [0,1] of piece k's fill (a palette cycled by k), and of the check square (dark blue), each
/// channel a whole multiple of 1/255.
std::array<double, 3> piece_fill_colour(int k);
std::array<double, 3> check_square_colour();

/// Draws `p` into `cr`, whose user space is millimetres on the page with the origin at the top left
/// of `p.bounds` and y down (the layout's y up is flipped). Leaves the context's state as it found it.
void draw_pattern(cairo_t* cr, const Pattern& p, const DrawOptions& opts = {});

}  // namespace unfurl
