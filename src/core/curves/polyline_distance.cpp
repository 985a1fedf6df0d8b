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

PolylineDistance::PolylineDistance(const MatrixX3d& P, bool closed, double cell_size) : P_(P) {
  if (P.rows() == 0) throw InvalidInput(error_message("polyline", "no points"));
  if (!P.allFinite()) throw InvalidInput(error_message("polyline", "non-finite coordinates"));
  const int n = static_cast<int>(P.rows());
  if (n == 1) seg_.push_back({0, 0});
  for (int i = 0; i + 1 < n; ++i) seg_.push_back({i, i + 1});
  if (closed && n > 2) seg_.push_back({n - 1, 0});
  double total = 0;
  for (const auto& s : seg_) total += (P.row(s(1)) - P.row(s(0))).norm();
  const Eigen::Vector3d lo = P.colwise().minCoeff().transpose(), hi = P.colwise().maxCoeff().transpose();
  const double extent = (hi - lo).maxCoeff();
  h_ = std::max({total / static_cast<double>(seg_.size()), std::isfinite(cell_size) ? cell_size : 0.0, 1e-9});
  // At most about 2^22 cells.
  h_ = std::max(h_, std::cbrt((hi - lo).cwiseMax(h_).prod() / 4194304.0));
  h_ = std::max(h_, extent / 4096);
  origin_ = lo;
  for (int k = 0; k < 3; ++k) n_(k) = std::max(1, static_cast<int>(std::floor((hi(k) - lo(k)) / h_)) + 1);
  start_.assign(static_cast<size_t>(n_.prod()) + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
      items_.resize(static_cast<size_t>(start_.back()));
      fill.assign(start_.begin(), start_.end() - 1);
    }
    for (int k = 0; k < static_cast<int>(seg_.size()); ++k) {
      const Eigen::Vector3d a = P.row(seg_[static_cast<size_t>(k)](0)), b = P.row(seg_[static_cast<size_t>(k)](1));
      const Eigen::Vector3i ca = cell(a.cwiseMin(b)), cb = cell(a.cwiseMax(b));
      for (int z = ca.z(); z <= cb.z(); ++z)
        for (int y = ca.y(); y <= cb.y(); ++y)
          for (int x = ca.x(); x <= cb.x(); ++x) {
            const size_t c = static_cast<size_t>(index({x, y, z}));
            if (pass == 0)
              ++start_[c + 1];
            else
              items_[static_cast<size_t>(fill[c]++)] = k;
          }
    }
  }
}

Eigen::Vector3i PolylineDistance::cell(const Eigen::Vector3d& x) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k)
    c(k) = static_cast<int>(std::clamp(std::floor((x(k) - origin_(k)) / h_), 0.0, static_cast<double>(n_(k) - 1)));
  return c;
}

int PolylineDistance::index(const Eigen::Vector3i& c) const { return (c.z() * n_.y() + c.y()) * n_.x() + c.x(); }

bool PolylineDistance::within(const Eigen::Vector3d& x, double radius) const {
  const double r2 = radius * radius;
  const Eigen::Vector3i c0 = cell(x);
  const int rmax = std::min(n_.maxCoeff(), static_cast<int>(std::ceil(radius / h_)) + 1);
  bool found = false;
  for (int r = 0; r <= rmax && !found; ++r)
    for_each_shell_cell(c0, r, Eigen::Vector3i::Zero(), n_ - Eigen::Vector3i::Ones(), [&](const Eigen::Vector3i& c) {
      if (found) return;
      const size_t ci = static_cast<size_t>(index(c));
      for (int j = start_[ci]; j < start_[ci + 1] && !found; ++j) {
        const Eigen::Vector2i s = seg_[static_cast<size_t>(items_[static_cast<size_t>(j)])];
        found = (nearest_on_segment(x, P_.row(s(0)), P_.row(s(1))) - x).squaredNorm() <= r2;
      }
    });
  return found;
}

PolylineNearest PolylineDistance::nearest(const Eigen::Vector3d& x, double radius) const {
  PolylineNearest best;
  double best2 = INFINITY;
  // x's cell clamped into the occupied range: as in surface_projection.cpp, shells around the clamped
  // cell bound the distance to everything not yet visited.
  const Eigen::Vector3i c0 = cell(x);
  const int rmax = n_.maxCoeff();
  const auto visit = [&](const Eigen::Vector3i& c) {
    const size_t ci = static_cast<size_t>(index(c));
    for (int j = start_[ci]; j < start_[ci + 1]; ++j) {
      const int k = items_[static_cast<size_t>(j)];
      const Eigen::Vector2i s = seg_[static_cast<size_t>(k)];
      const Eigen::Vector3d q = nearest_on_segment(x, P_.row(s(0)), P_.row(s(1)));
      const double d2 = (q - x).squaredNorm();
      if (d2 < best2) best2 = d2, best.point = q;
    }
  };
  for (int r = 0; r <= rmax; ++r) {
    for_each_shell_cell(c0, r, Eigen::Vector3i::Zero(), n_ - Eigen::Vector3i::Ones(), visit);
    const double reach = r * h_;
    if (std::sqrt(best2) <= reach || reach >= radius) break;
  }
  best.distance = std::sqrt(best2);
  if (!(best.distance <= radius)) best = PolylineNearest{};
  return best;
}

}  // namespace unfurl
