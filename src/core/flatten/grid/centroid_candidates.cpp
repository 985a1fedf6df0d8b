#include "core/flatten/grid/centroid_candidates.h"

#include <Eigen/Geometry>
#include <cmath>

namespace unfurl::detail {

bool frame_coords(const Eigen::Vector3d& Mr, const Eigen::Vector3d& Mkl, const Eigen::Vector3d& Mij,
                  const Eigen::Vector3d& n, double tol, double& x1, double& x2) {
  const double chord = (Mij - Mkl).norm();
  if (!(chord > tol)) {
    x1 = x2 = 0;
    return true;
  }
  const Eigen::Vector3d M1t = Mr + ((Mkl - Mr).dot(n)) * n;
  const Eigen::Vector3d M3t = Mij + ((Mkl - Mij).dot(n)) * n;
  Eigen::Vector3d e1p = Mkl - M1t;
  const double l1 = e1p.norm();
  const Eigen::Vector3d d3 = M3t - Mkl;
  const double l3 = d3.norm();
  if (!(l1 > tol) || !(l3 > tol)) return false;
  e1p /= l1;
  const Eigen::Vector3d e2p = n.cross(e1p);
  const Eigen::Vector3d M3p = (chord / l3) * d3;
  x1 = M3p.dot(e1p);
  x2 = M3p.dot(e2p);
  return std::isfinite(x1) && std::isfinite(x2);
}

}  // namespace unfurl::detail
