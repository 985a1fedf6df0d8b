#pragma once
/// The layout of a pattern with a seam allowance: the charts' shelf layout (shelf_layout.h) of their
/// own boxes grown by the furthest their cut lines reach, so that no cut line crosses another.
#include <vector>

#include "core/flatten/flattening.h"

namespace unfurl {

/// One placement per chart of `f` (no rotation): shelf_layout of each chart's own bounding box grown by
/// miter_limit x allowance_mm (the reach of a mitred corner) on every side.
std::vector<ChartPlacement> allowance_layout(const Flattening& f, double allowance_mm, double miter_limit = 2);

}  // namespace unfurl
