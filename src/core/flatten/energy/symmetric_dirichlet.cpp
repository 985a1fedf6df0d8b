#include "core/flatten/energy/symmetric_dirichlet.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "core/flatten/mesh/triangle_frame.h"

namespace unfurl {

double symmetric_dirichlet_density(const Eigen::Matrix2d& J) {
  const double d = J.determinant();
  if (!(d > 0)) return std::numeric_limits<double>::infinity();
  return J.squaredNorm() * (1 + 1 / (d * d));
}

void symmetric_dirichlet_derivatives(const Eigen::Matrix2d& J, Eigen::Vector4d& gradient, Eigen::Matrix4d& hessian) {
  const Eigen::Vector4d f(J(0, 0), J(1, 0), J(0, 1), J(1, 1));
  const double a = f.squaredNorm(), d = f[0] * f[3] - f[2] * f[1];
  const Eigen::Vector4d g(f[3], -f[2], -f[1], f[0]);  // d det / d f
  const double d2 = 1 / (d * d), d3 = d2 / d, d4 = d2 * d2;
  gradient = 2 * (1 + d2) * f - 2 * a * d3 * g;
  hessian = 2 * (1 + d2) * Eigen::Matrix4d::Identity() - 4 * d3 * (f * g.transpose() + g * f.transpose()) +
            6 * a * d4 * g * g.transpose();
  const double hd = 2 * a * d3;  // minus that times the Hessian of det
  hessian(0, 3) -= hd;
  hessian(3, 0) -= hd;
  hessian(1, 2) += hd;
  hessian(2, 1) += hd;
  // The eigenvalues of an isotropic energy's Hessian in 2D (Smith, de Goes and Kim 2019, section 4):
  // (psi_1 - psi_2) / (s1 - s2) (flip), psi_ii (scalings) and (psi_1 + psi_2) / (s1 + s2) (twist).
  // For psi_i = 2 s_i - 2 s_i^-3 the first two are positive; the twist's, with s = s1 + s2 and
  // s1^-3 + s2^-3 = s (s^2 - 3 det) / det^3, is 2 - 2 (s^2 - 3 det) / det^3, negative under
  // compression. Its eigenvector is vec(R90 R) / sqrt 2, R the rotation of J's polar decomposition.
  const double c = f[0] + f[3], sn = f[1] - f[2], s = std::hypot(c, sn);
  const double twist = 2 - 2 * (s * s - 3 * d) * d3;
  if (twist < 0 && s > 0) {
    // R = [[c, -sn], [sn, c]] / s; R90 R = [[-sn, -c], [c, -sn]] / s, column-major.
    const Eigen::Vector4d t = Eigen::Vector4d(-sn, c, -c, -sn) / (s * std::sqrt(2.0));
    hessian -= twist * t * t.transpose();
  }
}

SymmetricDirichletEnergy::SymmetricDirichletEnergy(const TriMesh& mesh) {
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (!keep[static_cast<size_t>(f)]) {
      ++dropped_;
      continue;
    }
    const std::array<Eigen::Vector2d, 3> x = triangle_local_frame(mesh, f);
    Eigen::Matrix2d rest;
    rest.col(0) = x[1] - x[0];
    rest.col(1) = x[2] - x[0];
    faces_.push_back({{mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)}, rest.inverse(), area[static_cast<size_t>(f)]});
    total_area_ += area[static_cast<size_t>(f)];
  }
  // The Hessian's pattern: unknowns 2v and 2v + 1 of vertex v couple with both of every vertex
  // sharing a face with v (itself included), column by column; then where each entry of every
  // face's 6x6 block lands in the values.
  const int nv = static_cast<int>(mesh.V.rows());
  std::vector<std::pair<int, int>> pairs;  // (column vertex, row vertex)
  pairs.reserve(faces_.size() * 9 + static_cast<size_t>(nv));
  for (int v = 0; v < nv; ++v) pairs.emplace_back(v, v);
  for (const Face& face : faces_)
    for (int a : face.v)
      for (int b : face.v) pairs.emplace_back(a, b);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<int> first(static_cast<size_t>(nv) + 1, 0);  // pairs of column vertex v: [first[v], first[v + 1])
  for (const auto& p : pairs) ++first[static_cast<size_t>(p.first) + 1];
  for (int v = 0; v < nv; ++v) first[static_cast<size_t>(v) + 1] += first[static_cast<size_t>(v)];
  const Eigen::Index n = 2 * static_cast<Eigen::Index>(nv);
  const Eigen::Index nnz = 4 * static_cast<Eigen::Index>(pairs.size());
  pattern_.resize(n, n);
  pattern_.resizeNonZeros(nnz);
  int* outer = pattern_.outerIndexPtr();
  int* inner = pattern_.innerIndexPtr();
  outer[0] = 0;
  for (int v = 0; v < nv; ++v) {
    const int len = first[static_cast<size_t>(v) + 1] - first[static_cast<size_t>(v)];
    for (int c = 0; c < 2; ++c) {
      const int col = 2 * v + c;
      outer[col + 1] = outer[col] + 2 * len;
      for (int i = 0; i < len; ++i) {
        const int w = pairs[static_cast<size_t>(first[static_cast<size_t>(v)] + i)].second;
        inner[outer[col] + 2 * i] = 2 * w;
        inner[outer[col] + 2 * i + 1] = 2 * w + 1;
      }
    }
  }
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + nnz, 0.0);
  slot_.resize(faces_.size() * 36);
  for (size_t k = 0; k < faces_.size(); ++k) {
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) {
        const int col = 2 * faces_[k].v[c / 2] + c % 2, row = 2 * faces_[k].v[r / 2] + r % 2;
        slot_[k * 36 + static_cast<size_t>(6 * r + c)] =
            static_cast<int>(std::lower_bound(inner + outer[col], inner + outer[col + 1], row) - inner);
      }
    }
  }
}

namespace {

// The Jacobian of the face's map: (u1 - u0, u2 - u0) times the inverse rest edges.
template <typename Face>
Eigen::Matrix2d jacobian(const Face& face, const MatrixX2d& U) {
  Eigen::Matrix2d ds;
  ds.col(0) = (U.row(face.v[1]) - U.row(face.v[0])).transpose();
  ds.col(1) = (U.row(face.v[2]) - U.row(face.v[0])).transpose();
  return ds * face.inv_rest;
}

}  // namespace

double SymmetricDirichletEnergy::value(const MatrixX2d& U) const {
  double e = 0;
  for (const Face& face : faces_) {
    const double psi = symmetric_dirichlet_density(jacobian(face, U));
    if (!std::isfinite(psi)) return std::numeric_limits<double>::infinity();
    e += face.area * psi;
  }
  return e;
}

double SymmetricDirichletEnergy::best_scale(const MatrixX2d& U) const {
  double a = 0, b = 0;
  for (const Face& face : faces_) {
    const Eigen::Matrix2d J = jacobian(face, U);
    const double d = J.determinant(), n = J.squaredNorm();
    if (!(d > 0)) return 1;
    a += face.area * n;
    b += face.area * n / (d * d);
  }
  return a > 0 && b > 0 ? std::pow(b / a, 0.25) : 1;
}

void SymmetricDirichletEnergy::derivatives(const MatrixX2d& U, MatrixX2d& gradient,
                                           Eigen::SparseMatrix<double>& hessian) const {
  gradient = MatrixX2d::Zero(U.rows(), 2);
  hessian = pattern_;
  double* values = hessian.valuePtr();
  std::fill(values, values + hessian.nonZeros(), 0.0);
  Eigen::Vector4d g;
  Eigen::Matrix4d h;
  for (size_t k = 0; k < faces_.size(); ++k) {
    const Face& face = faces_[k];
    symmetric_dirichlet_derivatives(jacobian(face, U), g, h);
    // vec(J)[i + 2j] = sum_k c(k, j) u_k[i]: D(i + 2j, 2k + i) = c(k, j).
    const Eigen::Matrix2d& b = face.inv_rest;
    const double c[3][2] = {{-b(0, 0) - b(1, 0), -b(0, 1) - b(1, 1)}, {b(0, 0), b(0, 1)}, {b(1, 0), b(1, 1)}};
    Eigen::Matrix<double, 4, 6> D = Eigen::Matrix<double, 4, 6>::Zero();
    for (int corner = 0; corner < 3; ++corner)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) D(i + 2 * j, 2 * corner + i) = c[corner][j];
    const Eigen::Matrix<double, 6, 1> gx = face.area * D.transpose() * g;
    const Eigen::Matrix<double, 6, 6> hx = face.area * D.transpose() * h * D;
    for (int r = 0; r < 6; ++r) {
      gradient(face.v[r / 2], r % 2) += gx[r];
      for (int col = 0; col < 6; ++col) values[slot_[k * 36 + static_cast<size_t>(6 * r + col)]] += hx(r, col);
    }
  }
}

}  // namespace unfurl
