#pragma once
/// The distance from points to a fixed 3D polyline (the initial curve of a smoothing, Lawonn 2014
/// section 3.2.4: the smoothed curve stays within a user-given distance of it), answered from a uniform
/// grid of its segments over its bounding box.
#include <Eigen/Core>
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
  /// the first). `cell` (mm, optional) sets the grid's cell size, e.g. the radius most queries use
  /// (at least the mean segment length is used). Throws InvalidInput for no rows or non-finite values.
  PolylineDistance(const MatrixX3d& P, bool closed, double cell = 0);
  /// The nearest point of the polyline to x among those within `radius` mm (infinity: any).
  PolylineNearest nearest(const Eigen::Vector3d& x, double radius = INFINITY) const;
  /// Whether some point of the polyline is within `radius` mm of x (stops at the first found).
  bool within(const Eigen::Vector3d& x, double radius) const;

 private:
  Eigen::Vector3i cell(const Eigen::Vector3d& x) const;
  int index(const Eigen::Vector3i& c) const;
  MatrixX3d P_;
  std::vector<Eigen::Vector2i> seg_;
  double h_ = 1;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i n_ = Eigen::Vector3i::Ones();  ///< cells along x, y, z of the polyline's box
  std::vector<int> start_, items_;               ///< CSR: the segments of each cell
};

}  // namespace unfurl
