#pragma once
/// Parsing the text form of a grid piece's initial curve (the type and describe_curve are in
/// charts/chart_curve.h, where every chart's curve is typed).
#include <string>

#include "core/flatten/charts/chart_curve.h"

namespace unfurl {

/// The inverse of describe_curve: "u=I", "v=J", "u=I:FROM-TO" or "u=I:FROM-end", indices 0..999999.
/// Throws InvalidInput naming the text and the expected form otherwise.
InitialCurve parse_initial_curve(const std::string& text);

}  // namespace unfurl
