#pragma once
/// The name every output gives a piece: the pattern's pieces, the nesting's messages and the glTF
/// export's nodes and meshes all call it, so a piece is called the same everywhere.
#include <string>

#include "core/flatten/charts/chart.h"

namespace unfurl {

/// The name of chart `c`, the `index`-th (0-based) of its flattening: what the cut calls it
/// (ChartFigures::name, e.g. "sole"), else "piece K" with K = index + 1.
std::string chart_name(const Chart& c, std::size_t index);

}  // namespace unfurl
