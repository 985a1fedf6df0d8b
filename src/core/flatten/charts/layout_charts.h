#pragma once
/// The layout of a flattening's charts in one texture space (the step II layout of Bennis et al.
/// 1991, section 2.1, for any method).
#include <vector>

#include "core/flatten/charts/chart.h"

namespace unfurl {

/// Sets every chart's placement so that the placed charts do not overlap: shelf_layout of their own
/// bounding boxes, no rotation.
void layout_charts(std::vector<Chart>& charts);

}  // namespace unfurl
