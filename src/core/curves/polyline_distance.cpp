#include "core/curves/polyline_distance.h"

#include <algorithm>
#include <cmath>

#include "core/curves/cell_shell.h"
#include "core/error.h"

namespace unfurl {

namespace {

Eigen::Vector3d nearest_on_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double s = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

}  // namespace

PolylineDistance::PolylineDistance(const MatrixX3d& P, bool closed) : P_(P) {
  if (P.rows() == 0) throw InvalidInput(error_message("polyline", "no points"));
  if (!P.allFinite()) throw InvalidInput(error_message("polyline", "non-finite coordinates"));
  const int n = static_cast<int>(P.rows());
  if (n == 1) seg_.push_back({0, 0});
  for (int i = 0; i + 1 < n; ++i) seg_.push_back({i, i + 1});
  if (closed && n > 2) seg_.push_back({n - 1, 0});
  double total = 0;
  for (const auto& s : seg_) total += (P.row(s(1)) - P.row(s(0))).norm();
  const double extent = (P.colwise().maxCoeff() - P.colwise().minCoeff()).maxCoeff();
  h_ = std::max({total / static_cast<double>(seg_.size()), extent / 4096, 1e-9});
  lo_ = Eigen::Vector3i::Constant(INT32_MAX);
  hi_ = Eigen::Vector3i::Constant(INT32_MIN);
  for (int k = 0; k < static_cast<int>(seg_.size()); ++k) {
    const Eigen::Vector3d a = P.row(seg_[static_cast<size_t>(k)](0)), b = P.row(seg_[static_cast<size_t>(k)](1));
    const Eigen::Vector3i ca = cell(a.cwiseMin(b)), cb = cell(a.cwiseMax(b));
    lo_ = lo_.cwiseMin(ca);
    hi_ = hi_.cwiseMax(cb);
    for (int z = ca.z(); z <= cb.z(); ++z)
      for (int y = ca.y(); y <= cb.y(); ++y)
        for (int x = ca.x(); x <= cb.x(); ++x) cells_[key({x, y, z})].push_back(k);
  }
}

Eigen::Vector3i PolylineDistance::cell(const Eigen::Vector3d& x) const {
  return (x / h_).array().floor().cast<int>();
}

std::int64_t PolylineDistance::key(const Eigen::Vector3i& c) const {
  const auto u = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)); };
  return static_cast<std::int64_t>((u(c.x()) * 73856093ULL) ^ (u(c.y()) * 19349663ULL << 21) ^ (u(c.z()) * 83492791ULL << 42));
}

PolylineNearest PolylineDistance::nearest(const Eigen::Vector3d& x, double radius) const {
  PolylineNearest best;
  double best2 = INFINITY;
  // x's cell clamped into the occupied range: as in surface_projection.cpp, shells around the clamped
  // cell bound the distance to everything not yet visited.
  const Eigen::Vector3i c0 = cell(x).cwiseMax(lo_).cwiseMin(hi_);
  const int rmax = (hi_ - lo_).maxCoeff() + 1;
  const auto visit = [&](const Eigen::Vector3i& c) {
    const auto it = cells_.find(key(c));
    if (it == cells_.end()) return;
    for (int k : it->second) {
      const Eigen::Vector2i s = seg_[static_cast<size_t>(k)];
      const Eigen::Vector3d q = nearest_on_segment(x, P_.row(s(0)), P_.row(s(1)));
      const double d2 = (q - x).squaredNorm();
      if (d2 < best2) best2 = d2, best.point = q;
    }
  };
  for (int r = 0; r <= rmax; ++r) {
    for_each_shell_cell(c0, r, lo_, hi_, visit);
    const double reach = r * h_;
    if (std::sqrt(best2) <= reach || reach > radius) break;
  }
  best.distance = std::sqrt(best2);
  if (!(best.distance <= radius)) best = PolylineNearest{};
  return best;
}

}  // namespace unfurl
