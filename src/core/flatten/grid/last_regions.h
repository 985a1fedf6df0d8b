#pragma once
/// The shoe last cut as in Figure 14 of Bennis et al. 1991: the sole, the interior (medial)
/// side and the exterior (lateral) side, each flattened as one piece around its middle curve C_.j
/// (running heel to toe), the growth bounded by the region instead of a threshold.
#include <array>

#include "core/flatten/registry.h"

namespace unfurl {

/// Index rectangles of the three regions on a grid of the shoe last (sole, interior, exterior),
/// from ShoeLast::region on the grid's v values; neighbouring regions share their border curve.
std::array<IndexRect, 3> last_region_rects(const SampledGrid& g);

/// The three pieces flattened with a grid method (revolution, geodesic, relax). Throws InvalidInput
/// if g is not a shoe-last grid or is too coarse to hold three bands (fewer than 7 samples in v).
Flattening flatten_last_regions(const SampledGrid& g, const std::string& method, const FlattenOptions& opts = {});

}  // namespace unfurl
