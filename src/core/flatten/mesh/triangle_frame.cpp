#include "core/flatten/mesh/triangle_frame.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace unfurl {

std::array<Eigen::Vector2d, 3> triangle_local_frame(const TriMesh& m, int f) {
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  if (!((b - a).cross(c - a).norm() > 0)) {
    // No plane (a repeated corner, or three collinear ones): the corners on the line of the longest
    // side, their distances along it kept. (The plane's frame of such a face was all zeros, which
    // made every side a target of length 0.)
    Eigen::Vector3d d = b - a;
    if ((c - a).squaredNorm() > d.squaredNorm()) d = c - a;
    if ((c - b).squaredNorm() > d.squaredNorm()) d = c - b;
    if (!(d.norm() > 0)) return {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    d.normalize();
    return {Eigen::Vector2d::Zero(), Eigen::Vector2d((b - a).dot(d), 0), Eigen::Vector2d((c - a).dot(d), 0)};
  }
  const Eigen::Vector3d e1 = (b - a).normalized();
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d e2 = n.cross(e1);
  return {Eigen::Vector2d::Zero(), Eigen::Vector2d((b - a).norm(), 0),
          Eigen::Vector2d((c - a).dot(e1), (c - a).dot(e2))};
}

std::vector<double> triangle_areas(const TriMesh& m) {
  std::vector<double> area(static_cast<size_t>(m.num_faces()));
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    area[static_cast<size_t>(f)] = 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

std::vector<bool> faces_with_area(const std::vector<double>& area) {
  double mean = 0;
  for (double a : area) mean += a;
  mean /= static_cast<double>(std::max<size_t>(area.size(), 1));
  std::vector<bool> keep(area.size());
  for (size_t f = 0; f < area.size(); ++f) keep[f] = area[f] > 1e-12 * mean && std::isfinite(area[f]);
  return keep;
}

}  // namespace unfurl
