#include "core/flatten/mesh/relax_step_bound.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <utility>

#include "core/geometry/cross2.h"

namespace unfurl {

namespace {

double signed_area(const MatrixX2d& U, const std::array<int, 3>& c) {
  const Eigen::Vector2d p0 = U.row(c[0]), p1 = U.row(c[1]), p2 = U.row(c[2]);
  return 0.5 * cross2(p1 - p0, p2 - p0);
}

}  // namespace

double fold_free_step(const MatrixX2d& U, const MatrixX2d& U_try, const std::vector<std::array<int, 3>>& faces,
                      const std::vector<double>& area_floor, int* limiting) {
  double t = 1;
  if (limiting) *limiting = -1;
  for (size_t k = 0; k < faces.size(); ++k) {
    const std::array<int, 3>& c = faces[k];
    const Eigen::Vector2d p0 = U.row(c[0]);
    const Eigen::Vector2d e1 = Eigen::Vector2d(U.row(c[1])) - p0, e2 = Eigen::Vector2d(U.row(c[2])) - p0;
    const Eigen::Vector2d d0 = U_try.row(c[0]) - U.row(c[0]);
    const Eigen::Vector2d f1 = Eigen::Vector2d(U_try.row(c[1]) - U.row(c[1])) - d0;
    const Eigen::Vector2d f2 = Eigen::Vector2d(U_try.row(c[2]) - U.row(c[2])) - d0;
    // A(s) - floor = a s^2 + b s + c0, A the signed area along the segment.
    const double a = 0.5 * cross2(f1, f2), b = 0.5 * (cross2(e1, f2) + cross2(f1, e2));
    const double c0 = 0.5 * cross2(e1, e2) - area_floor[k];
    double root = t;  // the smallest root in (0, t), if any
    if (!(c0 > 0)) {
      // At its floor already (a face degenerate in the start, whose floor is its own zero area): it
      // may not shrink further, A(s) - A(0) = a s^2 + b s >= 0, but may move as a whole or grow.
      if (b < 0 || (b == 0 && a < 0)) {
        if (limiting) *limiting = static_cast<int>(k);
        return 0;
      }
      if (a < 0 && -b / a < root) root = -b / a;
    } else if (std::abs(a) <= 1e-14 * (std::abs(b) + std::abs(c0))) {
      if (b < 0) root = std::min(root, -c0 / b);
    } else if (const double disc = b * b - 4 * a * c0; disc >= 0) {
      // The stable pair of roots q / a and c0 / q.
      const double q = -0.5 * (b + (b >= 0 ? std::sqrt(disc) : -std::sqrt(disc)));
      for (const double r : {q / a, q != 0 ? c0 / q : t})
        if (r > 0 && r < root) root = r;
    }
    if (root < t) {
      t = root;
      if (limiting) *limiting = static_cast<int>(k);
    }
  }
  return t < 1 ? 0.9 * t : 1.0;
}

bool outline_crosses(const MatrixX2d& U, const std::vector<std::array<int, 2>>& outline, std::array<int, 4>* pair) {
  const size_t n = outline.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  auto lo_x = [&](size_t k) { return std::min(U(outline[k][0], 0), U(outline[k][1], 0)); };
  auto hi_x = [&](size_t k) { return std::max(U(outline[k][0], 0), U(outline[k][1], 0)); };
  std::vector<double> lo(n);
  for (size_t k = 0; k < n; ++k) lo[k] = lo_x(k);
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return lo[i] < lo[j]; });
  auto orient = [&](int a, int b, int c) {
    return cross2(Eigen::Vector2d(U.row(b) - U.row(a)), Eigen::Vector2d(U.row(c) - U.row(a)));
  };
  std::vector<size_t> active;
  for (const size_t s : order) {
    const double x = lo[s];
    active.erase(std::remove_if(active.begin(), active.end(), [&](size_t k) { return hi_x(k) < x; }), active.end());
    const std::array<int, 2>& p = outline[s];
    const double ylo = std::min(U(p[0], 1), U(p[1], 1)), yhi = std::max(U(p[0], 1), U(p[1], 1));
    const double lp = (U.row(p[1]) - U.row(p[0])).norm();
    for (const size_t k : active) {
      const std::array<int, 2>& q = outline[k];
      if (p[0] == q[0] || p[0] == q[1] || p[1] == q[0] || p[1] == q[1]) continue;  // neighbours
      if (std::max(U(q[0], 1), U(q[1], 1)) < ylo || std::min(U(q[0], 1), U(q[1], 1)) > yhi) continue;
      const double e = 1e-12 * lp * (U.row(q[1]) - U.row(q[0])).norm();
      const double d1 = orient(p[0], p[1], q[0]), d2 = orient(p[0], p[1], q[1]);
      if (!((d1 > e && d2 < -e) || (d1 < -e && d2 > e))) continue;
      const double d3 = orient(q[0], q[1], p[0]), d4 = orient(q[0], q[1], p[1]);
      if ((d3 > e && d4 < -e) || (d3 < -e && d4 > e)) {
        if (pair) *pair = {p[0], p[1], q[0], q[1]};
        return true;
      }
    }
    active.push_back(s);
  }
  return false;
}

RelaxStepBound::RelaxStepBound(const std::vector<std::array<int, 3>>& faces, const std::vector<double>& area3d,
                               const MatrixX2d& U0)
    : faces_(faces), floor_(faces.size()) {
  double orientation = 0;
  for (const std::array<int, 3>& f : faces_) orientation += signed_area(U0, f);
  std::map<std::pair<int, int>, int> edge_use;
  for (size_t t = 0; t < faces_.size(); ++t) {
    if (orientation < 0) std::swap(faces_[t][1], faces_[t][2]);
    floor_[t] = kFoldBoundShare * std::min(area3d[t], signed_area(U0, faces_[t]));
    for (int j = 0; j < 3; ++j) {
      const int a = faces_[t][static_cast<size_t>(j)], b = faces_[t][static_cast<size_t>((j + 1) % 3)];
      ++edge_use[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [e, uses] : edge_use)
    if (uses == 1) outline_.push_back({e.first, e.second});
}

double RelaxStepBound::operator()(const MatrixX2d& U, const MatrixX2d& U_try) {
  int limiting = -1;
  double t = fold_free_step(U, U_try, faces_, floor_, &limiting);
  if (t < 1) {
    reason_ = "area";
    floor_face_ = faces_[static_cast<size_t>(limiting)];
  }
  if (!(t > 0)) return 0;
  for (int halving = 0; halving <= 10; ++halving, t *= 0.5) {
    trial_ = U + t * (U_try - U);
    if (!outline_crosses(trial_, outline_, &crossing_)) return t;
    reason_ = "outline";
  }
  return 0;
}

std::array<int, 4> RelaxStepBound::last_contact() const {
  if (std::string(reason_) == "outline") return crossing_;
  if (std::string(reason_) == "area") return {floor_face_[0], floor_face_[1], floor_face_[2], -1};
  return {-1, -1, -1, -1};
}

}  // namespace unfurl
