#pragma once
/// The distance from points to a fixed 3D polyline (the initial curve of a smoothing, Lawonn 2014
/// section 3.2.4: the smoothed curve stays within a user-given distance of it), answered from a hash
/// grid of its segments with cells as long as its mean segment.
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The nearest point of the polyline and its distance.
struct PolylineNearest {
  double distance = INFINITY;                         ///< mm; infinity when none is within the radius
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< the nearest point on the polyline
};

class PolylineDistance {
 public:
  /// The polyline through the rows of P (#P x 3, at least 1 row, finite; `closed` joins the last row to
  /// the first). Throws InvalidInput for no rows or non-finite values.
  PolylineDistance(const MatrixX3d& P, bool closed);
  /// The nearest point of the polyline to x among those within `radius` mm (infinity: any).
  PolylineNearest nearest(const Eigen::Vector3d& x, double radius = INFINITY) const;

 private:
  std::int64_t key(const Eigen::Vector3i& c) const;
  Eigen::Vector3i cell(const Eigen::Vector3d& x) const;
  MatrixX3d P_;
  std::vector<Eigen::Vector2i> seg_;
  double h_ = 1;
  Eigen::Vector3i lo_, hi_;  ///< the occupied cells' range
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

}  // namespace unfurl
