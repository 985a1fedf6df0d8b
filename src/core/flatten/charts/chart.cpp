#include "core/flatten/charts/chart.h"

#include <cmath>

namespace unfurl {

Eigen::Matrix2d ChartPlacement::linear() const {
  Eigen::Matrix2d R;
  R << std::cos(rotation), -std::sin(rotation), std::sin(rotation), std::cos(rotation);
  if (mirror) R.col(0) = -R.col(0);
  return R;
}

MatrixX2d ChartPlacement::apply(const MatrixX2d& P) const {
  if (rotation == 0 && !mirror) return P.rowwise() + translation.transpose();
  return (P * linear().transpose()).rowwise() + translation.transpose();
}

Eigen::Vector2d ChartPlacement::apply(const Eigen::Vector2d& p) const {
  if (rotation == 0 && !mirror) return p + translation;
  return linear() * p + translation;
}

Eigen::AlignedBox2d own_bounds(const Chart& c) {
  Eigen::AlignedBox2d b;
  if (c.mesh.UV.rows() > 0)
    b.extend(
        Eigen::AlignedBox2d(c.mesh.UV.colwise().minCoeff().transpose(), c.mesh.UV.colwise().maxCoeff().transpose()));
  return b;
}

}  // namespace unfurl
