#pragma once
/// The rotation of a tangent frame between two normals used by Algorithm 1 and the vertex gradients
/// (Lawonn 2014, eq. 11; internal to geometry/).
#include <Eigen/Core>

namespace unfurl::geometry_detail {

/// Applies to w (tangent: orthogonal to `from`) the smallest rotation taking the unit normal `from` onto the unit
/// normal `to` (antiparallel normals: w is negated, the half turn about any axis in the plane being arbitrary).
inline Eigen::Vector3d rotate_between_normals(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                              const Eigen::Vector3d& w) {
  const double ndot = from.dot(to);
  if (ndot <= -1 + 1e-15) return -w;
  const Eigen::Vector3d perp = to - ndot * from;
  const Eigen::Vector3d dperp = (from + to) / (1 + ndot);
  return w - dperp * w.dot(perp);
}

}  // namespace unfurl::geometry_detail
