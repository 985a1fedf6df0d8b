#include "core/flatten/energy/length_area_energy.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.h"
#include "core/flatten/mesh/triangle_frame.h"

namespace unfurl {

LengthAreaEnergy::LengthAreaEnergy(const TriMesh& mesh, double alpha)
    : alpha_(alpha), num_vertices_(mesh.num_vertices()) {
  if (!(alpha >= 0 && alpha <= 1)) throw InvalidInput(error_message("lae", "alpha must be in [0, 1]"));
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);
  const Eigen::Index nf = mesh.F.rows();
  Eigen::Index used = 0;
  for (Eigen::Index f = 0; f < nf; ++f) used += keep[static_cast<size_t>(f)] ? 1 : 0;
  faces_.resize(used, 3);
  face_area2_.resize(used);
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<size_t>(3 * used));
  Eigen::Index r = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    faces_.row(r) = mesh.F.row(f);
    face_area2_[r] = 2 * area[static_cast<size_t>(f)];
    surface_area_ += area[static_cast<size_t>(f)];
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
    ++r;
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<std::pair<int, int>> kept;
  std::vector<double> length2;
  for (const auto& [a, b] : edges) {
    const double l2 = (mesh.V.row(a) - mesh.V.row(b)).squaredNorm();
    if (!(l2 > 0)) continue;
    kept.emplace_back(a, b);
    length2.push_back(l2);
  }
  edges_.resize(static_cast<Eigen::Index>(kept.size()), 2);
  edge_length2_.resize(static_cast<Eigen::Index>(kept.size()));
  for (size_t e = 0; e < kept.size(); ++e) {
    edges_(static_cast<Eigen::Index>(e), 0) = kept[e].first;
    edges_(static_cast<Eigen::Index>(e), 1) = kept[e].second;
    edge_length2_[static_cast<Eigen::Index>(e)] = length2[e];
  }
}

double LengthAreaEnergy::evaluate(const MatrixX2d& U, MatrixX2d* grad, double w_length, double w_area) const {
  if (U.rows() != num_vertices_) throw InvalidInput(error_message("lae", "needs one flat point per vertex"));
  if (grad) grad->setZero(U.rows(), 2);
  const double* u = U.data();  // row-major: u[2 v], u[2 v + 1]
  double* g = grad ? grad->data() : nullptr;
  double length = 0, area = 0;
  // Eq. 39, each edge once with the factor 2 (two ordered pairs) x 2 (eq. 39's own factor).
  if (w_length != 0) {
    const double cl = 16 * w_length;  // d/dm_i of 4 s^2 / L2 = 16 s d / L2
    for (Eigen::Index e = 0; e < edges_.rows(); ++e) {
      const int i = edges_(e, 0), j = edges_(e, 1);
      const double dx = u[2 * i] - u[2 * j], dy = u[2 * i + 1] - u[2 * j + 1];
      const double L2 = edge_length2_[e], s = dx * dx + dy * dy - L2, sl = s / L2;
      length += s * sl;
      if (g) {
        const double c = cl * sl;
        g[2 * i] += c * dx, g[2 * i + 1] += c * dy;
        g[2 * j] -= c * dx, g[2 * j + 1] -= c * dy;
      }
    }
    length *= 4;
  }
  // Eq. 40, each triangle once with the factor 3 (its three corners give the same term).
  if (w_area != 0) {
    const double ca = 6 * w_area;  // d/dD of 3 s^2 / A2 = 6 s / A2
    for (Eigen::Index t = 0; t < faces_.rows(); ++t) {
      const int i = faces_(t, 0), j = faces_(t, 1), k = faces_(t, 2);
      const double ax = u[2 * j] - u[2 * i], ay = u[2 * j + 1] - u[2 * i + 1];
      const double bx = u[2 * k] - u[2 * i], by = u[2 * k + 1] - u[2 * i + 1];
      const double A2 = face_area2_[t], s = ax * by - ay * bx - A2, sa = s / A2;
      area += s * sa;
      if (g) {
        const double c = ca * sa;  // c dD/dm_j = c (b_y, -b_x), c dD/dm_k = c (-a_y, a_x)
        const double gjx = c * by, gjy = -c * bx, gkx = -c * ay, gky = c * ax;
        g[2 * j] += gjx, g[2 * j + 1] += gjy;
        g[2 * k] += gkx, g[2 * k + 1] += gky;
        g[2 * i] -= gjx + gkx, g[2 * i + 1] -= gjy + gky;
      }
    }
    area *= 3;
  }
  return w_length * length + w_area * area;
}

double LengthAreaEnergy::value(const MatrixX2d& U) const { return evaluate(U, nullptr, alpha_, 1 - alpha_); }

double LengthAreaEnergy::value_and_gradient(const MatrixX2d& U, MatrixX2d& grad) const {
  return evaluate(U, &grad, alpha_, 1 - alpha_);
}

double LengthAreaEnergy::length_term(const MatrixX2d& U) const { return evaluate(U, nullptr, 1, 0); }

double LengthAreaEnergy::area_term(const MatrixX2d& U) const { return evaluate(U, nullptr, 0, 1); }

Eigen::VectorXd signed_double_areas(const MatrixX3i& F, const MatrixX2d& U) {
  Eigen::VectorXd d(F.rows());
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector2d a = U.row(F(t, 1)) - U.row(F(t, 0)), b = U.row(F(t, 2)) - U.row(F(t, 0));
    d[t] = a.x() * b.y() - a.y() * b.x();
  }
  return d;
}

}  // namespace unfurl
