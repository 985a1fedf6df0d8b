#pragma once
/// A new layout for a finished flattening: the same charts at other placements (a nesting on a
/// sheet, pattern/nest_pieces.h), reassembled so that every output reads the new layout.
#include <vector>

#include "core/flatten/flattening.h"

namespace unfurl {

/// `f` with chart k at `placements[k]`, its whole mesh reassembled (assemble_flattening) from the
/// charts; the charts' meshes, figures and the method's notes unchanged. Throws InvalidInput when
/// there is not one placement per chart.
Flattening place_charts(const Flattening& f, const std::vector<ChartPlacement>& placements);

}  // namespace unfurl
