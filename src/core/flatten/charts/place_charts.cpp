#include "core/flatten/charts/place_charts.h"

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"

namespace unfurl {

Flattening place_charts(const Flattening& f, const std::vector<ChartPlacement>& placements) {
  if (placements.size() != f.charts.size())
    throw InvalidInput(error_message("layout", std::to_string(placements.size()) + " placements for " +
                                                   std::to_string(f.charts.size()) + " pieces"));
  std::vector<Chart> charts = f.charts;
  for (size_t k = 0; k < charts.size(); ++k) charts[k].placement = placements[k];
  Flattening out = assemble_flattening(f.method, f.source_V, std::move(charts), f.uv_scale_is_physical, f.notes);
  out.seam_match = f.seam_match;  // the same flat shapes, elsewhere
  return out;
}

}  // namespace unfurl
