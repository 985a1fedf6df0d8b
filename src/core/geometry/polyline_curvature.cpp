#include "core/geometry/polyline_curvature.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace unfurl {

PolylineCurvature polyline_geodesic_curvature(const MatrixX3d& P, const MatrixX3d& N, bool closed) {
  const auto n = static_cast<int>(P.rows());
  const char* where = "polyline_geodesic_curvature";
  if (n < 3) throw InvalidInput(error_message(where, "needs at least 3 points"));
  if (N.rows() != P.rows()) throw InvalidInput(error_message(where, "needs one normal per point"));
  if (!P.allFinite() || !N.allFinite()) throw InvalidInput(error_message(where, "points and normals must be finite"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PolylineCurvature out;
  out.kg = Eigen::VectorXd::Constant(n, nan);
  out.turning = Eigen::VectorXd::Constant(n, nan);
  double sum = 0;
  int count = 0;
  for (int k = 0; k < n; ++k) {
    const double len = N.row(k).norm();
    if (!(len > 0)) throw InvalidInput(error_message(where, "normal " + std::to_string(k) + " is zero"));
    if (!closed && (k == 0 || k == n - 1)) continue;
    const Eigen::Vector3d a = P.row((k + n - 1) % n), b = P.row(k), c = P.row((k + 1) % n);
    const Eigen::Vector3d nb = N.row(k).transpose() / len;
    Eigen::Vector3d t1 = b - a, t2 = c - b;
    const double l = 0.5 * (t1.norm() + t2.norm());
    t1 -= t1.dot(nb) * nb;
    t2 -= t2.dot(nb) * nb;
    if (!(t1.norm() > 0) || !(t2.norm() > 0) || !(l > 0)) continue;
    const double angle = std::atan2(t1.cross(t2).dot(nb), t1.dot(t2));
    out.turning[k] = angle;
    out.kg[k] = angle / l;
    out.total_turning += angle;
    sum += std::abs(angle / l);
    ++count;
  }
  out.mean_abs_kg = count > 0 ? sum / count : 0.0;
  return out;
}

}  // namespace unfurl
