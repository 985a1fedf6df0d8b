#include "core/pattern/pattern_layout.h"

#include "core/flatten/charts/place_charts.h"
#include "core/pattern/allowance_layout.h"

namespace unfurl {

PatternLayout pattern_layout(const Flattening& f, const PatternLayoutOptions& opts) {
  PatternLayout out;
  if (opts.sheet_width_mm) {
    NestOptions n;
    n.sheet_width_mm = *opts.sheet_width_mm;
    n.spacing_mm = opts.spacing_mm;
    n.allowance_mm = opts.allowance_mm;
    n.miter_limit = opts.miter_limit;
    n.grain_deg = opts.grain_deg;
    n.allow_mirror = opts.mirror_pieces;
    out.nest = nest_pieces(f, n);
    out.flat = place_charts(f, out.nest->placements);
  } else if (opts.allowance_mm > 0 && f.uv_scale_is_physical) {
    out.flat = place_charts(f, allowance_layout(f, opts.allowance_mm, opts.miter_limit));
  } else {
    out.flat = f;
  }
  return out;
}

}  // namespace unfurl
