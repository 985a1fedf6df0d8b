#include "core/flatten/grid/last_regions.h"

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/layout_charts.h"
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
  return flatten_last_regions(g, LastRegionMethods{method, method, method}, opts);
}

Flattening flatten_last_regions(const SampledGrid& g, const LastRegionMethods& methods, const FlattenOptions& opts) {
  const std::array<IndexRect, 3> rects = last_region_rects(g);
  const Eigen::VectorXi weld = grid_weld_map(g);
  const std::uint64_t grid_id = grid_identity(g);
  std::vector<Chart> charts;
  const std::array<const char*, 3> names = {"sole", "interior", "exterior"};
  for (size_t k = 0; k < rects.size(); ++k) {
    const IndexRect& part = rects[k];
    const MethodInfo& info = find_method(methods[k]);
    FlattenOptions o = opts;
    o.pieces.part = part;
    o.pieces.grow = {1e300, 1e300};
    o.pieces.curve_grow.clear();
    o.pieces.auto_cover = false;
    o.pieces.curves = {{InitialCurve::Family::V, (part.j0 + part.j1) / 2, 0, -1}};
    for (const GridPiece& p : flatten_pieces(g, develop_function(methods[k], opts), o.pieces)) {
      charts.push_back(grid_chart(g, weld, p, methods[k], info.options_identity(opts), grid_id));
      charts.back().figures.name = names[k];
    }
  }
  layout_charts(charts);
  MatrixX3d V(weld.maxCoeff() + 1, 3);
  for (int k = 0; k < weld.size(); ++k) V.row(weld[k]) = g.M.row(k);
  const bool one = methods[0] == methods[1] && methods[1] == methods[2];
  Flattening f = assemble_flattening(one ? methods[0] : methods[0] + "," + methods[1] + "," + methods[2], V,
                                     std::move(charts), true,
                                     {"shoe last cut into sole, interior side and exterior side (Bennis Fig. 14)"});
  return opts.seams.match ? match_seams(f, opts.seams) : f;
}

LastRegionMethods parse_last_region_methods(const std::string& text) {
  LastRegionMethods m;
  size_t k = 0, start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    if (k == m.size()) throw InvalidInput(error_message(text, "expected three method names A,B,C (sole, interior, exterior)"));
    m[k++] = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (k != m.size()) throw InvalidInput(error_message(text, "expected three method names A,B,C (sole, interior, exterior)"));
  for (const std::string& name : m) {
    const MethodInfo& info = find_method(name);  // unknown: InvalidInput listing the known ones
    if (!info.pieces || !info.grids)
      throw InvalidInput(error_message(text, "method " + name + " grows no pieces from initial curves"));
  }
  return m;
}

}  // namespace unfurl
