#include "core/flatten/energy/length_area_energy.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.h"
#include "core/flatten/mesh/triangle_frame.h"

namespace unfurl {

LengthAreaEnergy::LengthAreaEnergy(const TriMesh& mesh, double alpha) : alpha_(alpha), num_vertices_(mesh.num_vertices()) {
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
  double length = 0, area = 0;
  // Eq. 39, each edge once with the factor 2 (two ordered pairs) x 2 (eq. 39's own factor).
  if (w_length != 0) {
    for (Eigen::Index e = 0; e < edges_.rows(); ++e) {
      const int i = edges_(e, 0), j = edges_(e, 1);
      const Eigen::Vector2d d = U.row(i) - U.row(j);
      const double L2 = edge_length2_[e], s = d.squaredNorm() - L2;
      length += s * s / L2;
      if (grad) {
        const Eigen::Vector2d g = (4 * w_length * 4 * s / L2) * d;  // d/dm_i of 4 s^2 / L2
        grad->row(i) += g;
        grad->row(j) -= g;
      }
    }
    length *= 4;
  }
  // Eq. 40, each triangle once with the factor 3 (its three corners give the same term).
  if (w_area != 0) {
    for (Eigen::Index t = 0; t < faces_.rows(); ++t) {
      const int i = faces_(t, 0), j = faces_(t, 1), k = faces_(t, 2);
      const Eigen::Vector2d a = U.row(j) - U.row(i), b = U.row(k) - U.row(i);
      const double A2 = face_area2_[t], s = a.x() * b.y() - a.y() * b.x() - A2;
      area += s * s / A2;
      if (grad) {
        const double c = 3 * w_area * 2 * s / A2;
        const Eigen::Vector2d gj(c * b.y(), -c * b.x()), gk(-c * a.y(), c * a.x());  // c dD/dm_j, c dD/dm_k
        grad->row(j) += gj;
        grad->row(k) += gk;
        grad->row(i) -= gj + gk;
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
