#include "core/flatten/grid/angle_preserver.h"

#include <Eigen/Geometry>

namespace unfurl {

Eigen::Vector2d angle_preserver(const Eigen::Vector3d& M1, const Eigen::Vector3d& M2, const Eigen::Vector3d& M3,
                                const Eigen::Vector3d& n2, const Eigen::Vector2d& P1, const Eigen::Vector2d& P2) {
  const double chord = (M3 - M2).norm();
  if (!(chord > 0)) return P2;
  // Step 1: projections onto the tangent plane at M2.
  const Eigen::Vector3d M1t = M1 + ((M2 - M1).dot(n2)) * n2;
  const Eigen::Vector3d M3t = M3 + ((M2 - M3).dot(n2)) * n2;
  // Step 2: dilation about M2 keeping the chord length.
  const Eigen::Vector3d d3 = M3t - M2;
  const double l3 = d3.norm();
  // Step 3: local frame in the tangent plane and its planar counterpart.
  Eigen::Vector3d e1p = M2 - M1t;
  const double l1 = e1p.norm();
  Eigen::Vector2d e1 = P2 - P1;
  const double lp = e1.norm();
  if (!(lp > 0)) {
    e1 = Eigen::Vector2d(0, 1);
  } else {
    e1 /= lp;
  }
  if (!(l3 > 1e-300)) return P2 + chord * e1;  // M3 along the normal: no tangent direction to keep
  const Eigen::Vector3d M3p = M2 + (chord / l3) * d3;
  if (!(l1 > 1e-300)) return P2 + chord * e1;
  e1p /= l1;
  const Eigen::Vector3d e2p = n2.cross(e1p);
  const double x1 = (M3p - M2).dot(e1p), x2 = (M3p - M2).dot(e2p);
  const Eigen::Vector2d e2(-e1.y(), e1.x());
  return P2 + x1 * e1 + x2 * e2;
}

}  // namespace unfurl
