#pragma once
/// The shoe last cut as in Figure 14 of Bennis et al. 1991: the sole, the interior (medial)
/// side and the exterior (lateral) side, each flattened as one piece around its middle curve C_.j
/// (running heel to toe), the growth bounded by the region instead of a threshold.
#include <array>
#include <string>

#include "core/flatten/registry.h"

namespace unfurl {

/// Index rectangles of the three regions on a grid of the shoe last (sole, interior, exterior),
/// from ShoeLast::region on the grid's v values; neighbouring regions share their border curve.
std::array<IndexRect, 3> last_region_rects(const SampledGrid& g);

/// One grid piece method per region, in the order of last_region_rects: sole, interior, exterior.
using LastRegionMethods = std::array<std::string, 3>;

/// The three pieces flattened with a grid method (revolution, geodesic, relax). Throws InvalidInput
/// if g is not a shoe-last grid or is too coarse to hold three bands (fewer than 7 samples in v).
/// With opts.seams.match the three pieces' seams are then matched (charts/match_seams.h).
Flattening flatten_last_regions(const SampledGrid& g, const std::string& method, const FlattenOptions& opts = {});

/// Figure 14 as the paper does it, a method per piece: e.g. {"geodesic", "relax", "relax"}, the sole
/// (relatively flat) developed by geodesic curvature preservation, both sides relaxed (section 5).
/// Each region reads the options of its own method from `opts`; each chart's figures.method is its
/// region's method, and Flattening::method the three names joined by commas ("geodesic,relax,relax"),
/// or the one name when they agree. Throws InvalidInput as above and for a method that grows no
/// pieces (naming it).
Flattening flatten_last_regions(const SampledGrid& g, const LastRegionMethods& methods,
                                const FlattenOptions& opts = {});

/// Parses "A,B,C" (three grid piece method names, the regions' order) into LastRegionMethods.
/// Throws InvalidInput naming the text when it has not three names or one is not a piece method.
LastRegionMethods parse_last_region_methods(const std::string& text);

}  // namespace unfurl
