#pragma once
/// The direction of an initial curve in the plane once flattened: the pattern's default grain line
/// (ChartFigures::curve_direction, pattern/grain_line.h) of a piece grown around a curve.
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Unit least-squares direction of the flat points `P` (#points x 2, in order along the curve): the
/// eigenvector of the largest eigenvalue of their covariance (the line that fits them best, which is
/// the chord's direction for points on a line), signed to point from the first point towards the
/// last (a closed curve: towards the point furthest along the line from the first). Zero for fewer
/// than two distinct points.
Eigen::Vector2d curve_flat_direction(const MatrixX2d& P);

}  // namespace unfurl
