#include "core/flatten/charts/chart.h"

#include <cmath>

namespace unfurl {

MatrixX2d ChartPlacement::apply(const MatrixX2d& P) const {
  if (rotation == 0) return P.rowwise() + translation.transpose();
  Eigen::Matrix2d R;
  R << std::cos(rotation), -std::sin(rotation), std::sin(rotation), std::cos(rotation);
  return (P * R.transpose()).rowwise() + translation.transpose();
}

Eigen::Vector2d ChartPlacement::apply(const Eigen::Vector2d& p) const {
  if (rotation == 0) return p + translation;
  return Eigen::Rotation2Dd(rotation) * p + translation;
}

Eigen::AlignedBox2d own_bounds(const Chart& c) {
  Eigen::AlignedBox2d b;
  if (c.mesh.UV.rows() > 0)
    b.extend(
        Eigen::AlignedBox2d(c.mesh.UV.colwise().minCoeff().transpose(), c.mesh.UV.colwise().maxCoeff().transpose()));
  return b;
}

}  // namespace unfurl
