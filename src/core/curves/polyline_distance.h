#pragma once
/// The distance from points to a fixed 3D polyline (the initial curve of a smoothing, Lawonn 2014
/// section 3.2.4: the smoothed curve stays within a user-given distance of it), answered from a uniform
/// grid of its segments over its bounding box.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The nearest point of the polyline and its distance.
struct PolylineNearest {
  double distance = INFINITY;                         ///< mm; infinity when none is within the radius
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< the nearest point on the polyline
  int segment = -1;                                   ///< its segment (row k to row k + 1; -1: none)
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
  /// As within(x, radius), first trying the segments `hint` - 4 .. `hint` + 4 (along the polyline) and
  /// then the grid; `hint` becomes the segment found (unchanged when none). A caller walking along a
  /// curve near the polyline keeps one hint and mostly answers from those few segments.
  bool within(const Eigen::Vector3d& x, double radius, int& hint) const;
  /// Whether every point of the segment x0-x1 is within `radius` mm of the polyline: the parameters s
  /// in [0, 1] for which x0 + s (x1 - x0) lies in the capsule of radius `radius` about one polyline
  /// segment form an interval (the capsule is convex; found exactly from the line's intersections
  /// with its cylinder and two balls), and the segment is inside the envelope exactly when these
  /// intervals cover [0, 1] (up to 1e-12). `hint` as in within(). A segment of zero length is within()
  /// of its point. The answer is that of the cover by every capsule; it is found from few of them where
  /// it can be: a cover by the capsules about the hint (and about a segment within kWalk = 32 of it
  /// holding an end the hint's miss) proves it inside, and a point of it farther than the radius from
  /// every segment near that point (an end, or a point those capsules miss) proves it out.
  bool segment_within(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, double radius, int& hint) const;
  /// The largest distance (mm) of a point of the segment x0-x1 from the polyline, to within `tol` mm
  /// (> 0): branch and bound over halvings. A piece's bound is the least, over the polyline segments
  /// near it, of the larger of that segment's distances from the piece's two ends (the distance to one
  /// segment is convex along a line), so a piece running along the polyline is settled at once.
  double segment_deviation(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, double tol) const;
  /// The same with the ends' distances from the polyline given (e0 = nearest(x0).distance, e1 likewise),
  /// for a caller that has them.
  double segment_deviation(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, double tol, double e0,
                           double e1) const;

 private:
  Eigen::Vector3i cell(const Eigen::Vector3d& x) const;
  int index(const Eigen::Vector3i& c) const;
  bool segment_near(int k, const Eigen::Vector3d& x, double r2) const;
  /// The squared distance (mm^2) of x from polyline segment k.
  double segment_dist2(int k, const Eigen::Vector3d& x) const;
  /// Whether no polyline segment comes within `radius` mm of x (every segment in the cells of x's box
  /// grown by the radius is tested).
  bool outside(const Eigen::Vector3d& x, double radius) const;
  /// The segments (sorted, once each) in the cells that the box of x0-x1 grown by r meets: a superset
  /// of those within r of the segment x0-x1.
  std::vector<int> segments_near(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, double r) const;
  /// The interval of s in [0, 1] for which x0 + s d is within the capsule of radius r about segment k
  /// (first > second when empty).
  std::pair<double, double> capsule_interval(int k, const Eigen::Vector3d& x0, const Eigen::Vector3d& d, double r) const;
  /// A polyline segment's ends and what the distance tests use of it, computed once.
  struct SegmentData {
    Eigen::Vector3d a, b, ab, u;  ///< ends, b - a, its direction (zero for a point)
    double l2 = 0, L = 0;         ///< |b - a|^2, |b - a|
  };
  MatrixX3d P_;
  std::vector<Eigen::Vector2i> seg_;
  std::vector<SegmentData> sd_;
  double h_ = 1;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i n_ = Eigen::Vector3i::Ones();  ///< cells along x, y, z of the polyline's box
  std::vector<int> start_, items_;               ///< CSR: the segments of each cell
};

}  // namespace unfurl
