#pragma once
/// The cells at Chebyshev distance exactly r from a cell of a 3D grid, the visiting order of the
/// growing-shell searches (surface_projection.cpp, polyline_distance.cpp): O(r^2) cells per shell.
#include <Eigen/Core>

namespace unfurl {

/// Calls visit(cell) for every cell c with max_k |c_k - c0_k| == r and lo <= c <= hi componentwise.
template <class Visit>
void for_each_shell_cell(const Eigen::Vector3i& c0, int r, const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, Visit&& visit) {
  for (int z = c0.z() - r; z <= c0.z() + r; ++z) {
    if (z < lo.z() || z > hi.z()) continue;
    const bool zface = z == c0.z() - r || z == c0.z() + r;
    for (int y = c0.y() - r; y <= c0.y() + r; ++y) {
      if (y < lo.y() || y > hi.y()) continue;
      if (zface || y == c0.y() - r || y == c0.y() + r) {
        for (int x = std::max(c0.x() - r, lo.x()); x <= std::min(c0.x() + r, hi.x()); ++x) visit(Eigen::Vector3i(x, y, z));
      } else {
        if (c0.x() - r >= lo.x()) visit(Eigen::Vector3i(c0.x() - r, y, z));
        if (r > 0 && c0.x() + r <= hi.x()) visit(Eigen::Vector3i(c0.x() + r, y, z));
      }
    }
  }
}

}  // namespace unfurl
