#include "core/pattern/grain_line.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace unfurl {

Eigen::Vector2d grain_direction(const Chart& c, std::optional<double> angle_deg) {
  Eigen::Vector2d own(1, 0);
  if (angle_deg) {
    const double a = *angle_deg * std::numbers::pi / 180.0;
    own = {std::cos(a), std::sin(a)};
  } else if (c.figures.curve_direction.norm() > 0.5) {
    own = c.figures.curve_direction.normalized();
  } else if (c.mesh.UV.rows() >= 2) {
    const Eigen::RowVector2d mean = c.mesh.UV.colwise().mean();
    const MatrixX2d D = c.mesh.UV.rowwise() - mean;
    const Eigen::Matrix2d C = D.transpose() * D;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    own = es.eigenvectors().col(1);  // eigenvalues ascending
    if (own.x() < 0 || (own.x() == 0 && own.y() < 0)) own = -own;
  }
  return c.placement.linear() * own;
}

}  // namespace unfurl
