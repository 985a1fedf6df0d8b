#include "core/flatten/grid/last_regions.h"

#include "core/error.h"
#include "core/surface/shoe_last.h"

namespace unfurl {

std::array<IndexRect, 3> last_region_rects(const SampledGrid& g) {
  if (g.surface_name != "shoe-last") throw InvalidInput(error_message(g.surface_name, "is not a shoe last"));
  if (g.nv < 7) throw InvalidInput(error_message("shoe-last", "needs at least 7 samples in v to cut three regions"));
  int jlo = 0, jhi = g.nv - 1;
  while (jlo + 1 < g.nv && g.v[jlo + 1] <= -ShoeLast::sole_v) ++jlo;
  while (jhi - 1 > 0 && g.v[jhi - 1] >= ShoeLast::sole_v) --jhi;
  jlo = std::max(jlo, 1);
  jhi = std::min(jhi, g.nv - 2);
  return {IndexRect{0, g.nu - 1, jlo, jhi}, IndexRect{0, g.nu - 1, 0, jlo}, IndexRect{0, g.nu - 1, jhi, g.nv - 1}};
}

Flattening flatten_last_regions(const SampledGrid& g, const std::string& method, const FlattenOptions& opts) {
  std::vector<GridPiece> pieces;
  for (const IndexRect& part : last_region_rects(g)) {
    FlattenOptions o = opts;
    o.pieces.part = part;
    o.pieces.grow = {1e300, 1e300};
    o.pieces.auto_cover = false;
    o.pieces.curves = {{InitialCurve::Family::V, (part.j0 + part.j1) / 2, 0, -1}};
    std::vector<GridPiece> p = flatten_pieces(g, develop_function(method, opts), o.pieces);
    pieces.insert(pieces.end(), p.begin(), p.end());
  }
  Flattening f = grid_flattening(g, pieces, method, find_method(method).options_identity(opts));
  f.notes.push_back("shoe last cut into sole, interior side and exterior side (Bennis Fig. 14)");
  return f;
}

}  // namespace unfurl
