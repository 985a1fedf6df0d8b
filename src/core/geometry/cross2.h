#pragma once
/// The 2D cross product and orientation of flat points: the signed areas every flat check here is
/// built on (flip tests, overlap tests, the fold bound, curves in a flat frame).
#include <Eigen/Core>

namespace unfurl {

/// a.x b.y - a.y b.x: twice the signed area of the triangle (0, a, b), > 0 when b turns
/// counter-clockwise from a.
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// cross2(q - p, r - p): twice the signed area of the triangle (p, q, r), > 0 when it is
/// counter-clockwise, 0 when the three are collinear.
inline double orient2(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
  return cross2(q - p, r - p);
}

}  // namespace unfurl
