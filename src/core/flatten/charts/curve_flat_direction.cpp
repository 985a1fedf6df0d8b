#include "core/flatten/charts/curve_flat_direction.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace unfurl {

Eigen::Vector2d curve_flat_direction(const MatrixX2d& P) {
  if (P.rows() < 2) return Eigen::Vector2d::Zero();
  const Eigen::RowVector2d mean = P.colwise().mean();
  const MatrixX2d D = P.rowwise() - mean;
  const Eigen::Matrix2d C = D.transpose() * D;
  if (!(C.trace() > 0)) return Eigen::Vector2d::Zero();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
  Eigen::Vector2d d = es.eigenvectors().col(1);  // eigenvalues ascending
  double along = (P.row(P.rows() - 1) - P.row(0)).dot(d.transpose());
  if (std::abs(along) < 1e-12 * std::sqrt(C.trace())) {  // closed: towards the furthest point
    const Eigen::VectorXd s = (P.rowwise() - P.row(0)) * d;
    Eigen::Index far = 0;
    s.cwiseAbs().maxCoeff(&far);
    along = s(far);
  }
  return along < 0 ? Eigen::Vector2d(-d) : d;
}

}  // namespace unfurl
