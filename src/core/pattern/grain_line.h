#pragma once
/// The grain line of a pattern piece: the direction the piece must lie along the fabric's warp.
#include <Eigen/Core>
#include <optional>

#include "core/flatten/charts/chart.h"

namespace unfurl {

/// Unit grain direction of `c` in the layout frame: `angle_deg` (counter-clockwise from the layout's
/// x axis, in the chart's own frame, so it turns with the chart's placement) when given; else the
/// chord of its initial curve (ChartFigures::curve_direction) when it has one; else the principal
/// axis of its flat points (the eigenvector of the largest eigenvalue of their covariance, its sign
/// chosen with a non-negative x, then y, component in the own frame); turned (and mirrored) by the
/// chart's placement.
Eigen::Vector2d grain_direction(const Chart& c, std::optional<double> angle_deg = std::nullopt);

}  // namespace unfurl
