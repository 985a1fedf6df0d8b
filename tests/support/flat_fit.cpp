#include "support/flat_fit.h"

#include <Eigen/Dense>
#include <cmath>

namespace unfurl::test {

Circle2 fit_circle(const std::vector<Eigen::Vector2d>& pts) {
  Eigen::MatrixXd A(pts.size(), 3);
  Eigen::VectorXd b(pts.size());
  for (size_t k = 0; k < pts.size(); ++k) {
    A.row(static_cast<Eigen::Index>(k)) << 2 * pts[k].x(), 2 * pts[k].y(), 1;
    b[static_cast<Eigen::Index>(k)] = pts[k].squaredNorm();
  }
  const Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  Circle2 c;
  c.centre = s.head<2>();
  c.radius = std::sqrt(s[2] + c.centre.squaredNorm());
  double sq = 0;
  for (const auto& p : pts) sq += std::pow((p - c.centre).norm() - c.radius, 2);
  c.rms = std::sqrt(sq / static_cast<double>(pts.size()));
  return c;
}

double rigid_rms(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  Eigen::Vector2d ca = Eigen::Vector2d::Zero(), cb = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < a.size(); ++k) {
    ca += a[k];
    cb += b[k];
  }
  ca /= static_cast<double>(a.size());
  cb /= static_cast<double>(b.size());
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  for (size_t k = 0; k < a.size(); ++k) H += (a[k] - ca) * (b[k] - cb).transpose();
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d R = svd.matrixV() * svd.matrixU().transpose();
  if (R.determinant() < 0) {
    Eigen::Matrix2d D = Eigen::Matrix2d::Identity();
    D(1, 1) = -1;
    R = svd.matrixV() * D * svd.matrixU().transpose();
  }
  double sq = 0;
  for (size_t k = 0; k < a.size(); ++k) sq += (R * (a[k] - ca) - (b[k] - cb)).squaredNorm();
  return std::sqrt(sq / static_cast<double>(a.size()));
}

double convergence_order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

}  // namespace unfurl::test
