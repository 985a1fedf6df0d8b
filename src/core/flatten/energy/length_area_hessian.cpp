#include "core/flatten/energy/length_area_hessian.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace unfurl {

namespace {

// Local pairs (r, c), c <= r, of n unknowns, in the order the slots are stored.
template <int N>
constexpr int num_lower = N*(N + 1) / 2;

}  // namespace

LengthAreaHessian::LengthAreaHessian(const LengthAreaEnergy& E) : E_(E) {
  const int nv = E.num_vertices();
  const MatrixX3i& F = E.faces();
  std::vector<std::pair<int, int>> pairs;  // (column vertex a, row vertex b), b >= a
  pairs.reserve(static_cast<size_t>(3 * F.rows() + nv));
  for (int v = 0; v < nv; ++v) pairs.emplace_back(v, v);
  for (Eigen::Index t = 0; t < F.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = F(t, k), b = F(t, (k + 1) % 3);
      pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<int> first(static_cast<size_t>(nv) + 1, 0);  // pairs of column vertex a: [first[a], first[a + 1])
  for (const auto& p : pairs) ++first[static_cast<size_t>(p.first) + 1];
  for (int v = 0; v < nv; ++v) first[static_cast<size_t>(v) + 1] += first[static_cast<size_t>(v)];
  const Eigen::Index n = 2 * static_cast<Eigen::Index>(nv);
  // Column 2a takes rows 2a, 2a + 1 and 2b, 2b + 1 of every b > a; column 2a + 1 the same without 2a.
  const Eigen::Index nnz = 4 * static_cast<Eigen::Index>(pairs.size()) - nv;
  pattern_.resize(n, n);
  pattern_.resizeNonZeros(nnz);
  int* outer = pattern_.outerIndexPtr();
  int* inner = pattern_.innerIndexPtr();
  outer[0] = 0;
  int pos = 0;
  for (int a = 0; a < nv; ++a) {
    for (int c = 0; c < 2; ++c) {
      for (int k = first[static_cast<size_t>(a)]; k < first[static_cast<size_t>(a) + 1]; ++k) {
        const int b = pairs[static_cast<size_t>(k)].second;
        if (b == a) {
          if (c == 0) inner[pos++] = 2 * a;
          inner[pos++] = 2 * a + 1;
        } else {
          inner[pos++] = 2 * b;
          inner[pos++] = 2 * b + 1;
        }
      }
      outer[2 * a + c + 1] = pos;
    }
  }
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + nnz, 0.0);
  auto slot = [outer, inner](int p, int q) {  // position of entry (max, min) of unknowns p, q
    const int row = std::max(p, q), col = std::min(p, q);
    return static_cast<int>(std::lower_bound(inner + outer[col], inner + outer[col + 1], row) - inner);
  };
  const Eigen::MatrixX2i& edges = E.edges();
  edge_slot_.resize(static_cast<size_t>(edges.rows()) * num_lower<4>);
  for (Eigen::Index e = 0; e < edges.rows(); ++e) {
    const int unknown[4] = {2 * edges(e, 0), 2 * edges(e, 0) + 1, 2 * edges(e, 1), 2 * edges(e, 1) + 1};
    int* s = &edge_slot_[static_cast<size_t>(e) * num_lower<4>];
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c <= r; ++c) *s++ = slot(unknown[r], unknown[c]);
  }
  face_slot_.resize(static_cast<size_t>(F.rows()) * num_lower<6>);
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    int unknown[6];
    for (int k = 0; k < 6; ++k) unknown[k] = 2 * F(t, k / 2) + k % 2;
    int* s = &face_slot_[static_cast<size_t>(t) * num_lower<6>];
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c <= r; ++c) *s++ = slot(unknown[r], unknown[c]);
  }
}

void LengthAreaHessian::assemble(const MatrixX2d& U, double barrier_x0, FoldBarrier::Shape shape, Curvature curvature,
                                 Eigen::SparseMatrix<double>& H) const {
  const bool exact = curvature == Curvature::Exact;
  H = pattern_;
  double* h = H.valuePtr();
  const double* u = U.data();  // row-major: u[2 v], u[2 v + 1]
  const double alpha = E_.alpha();
  if (alpha != 0) {
    const Eigen::MatrixX2i& edges = E_.edges();
    const Eigen::VectorXd& L2 = E_.edge_length2();
    for (Eigen::Index e = 0; e < edges.rows(); ++e) {
      const int i = edges(e, 0), j = edges(e, 1);
      const double dx = u[2 * i] - u[2 * j], dy = u[2 * i + 1] - u[2 * j + 1];
      const double c = 4 * alpha / L2[e], s0 = dx * dx + dy * dy - L2[e], s = exact ? s0 : std::max(s0, 0.0);
      const double K[2][2] = {{c * (8 * dx * dx + 4 * s), c * 8 * dx * dy},
                              {c * 8 * dx * dy, c * (8 * dy * dy + 4 * s)}};
      const int* slot = &edge_slot_[static_cast<size_t>(e) * num_lower<4>];
      for (int r = 0; r < 4; ++r)
        for (int q = 0; q <= r; ++q) h[*slot++] += ((r / 2 == q / 2) ? 1 : -1) * K[r % 2][q % 2];
    }
  }
  // The determinant's Hessian in (e1, e2) = (u_j - u_i, u_k - u_i) is M = [[0, R], [R^T, 0]],
  // R = [[0, 1], [-1, 0]], with M^2 = I: eigenvalues +-1, projectors P+- = (I +- M) / 2. Q+- below
  // are P+- pulled back to (u_i, u_j, u_k): T^T P+- T with e = T u.
  static const auto Q = [] {
    std::array<Eigen::Matrix<double, 6, 6>, 2> q;
    Eigen::Matrix<double, 4, 6> T = Eigen::Matrix<double, 4, 6>::Zero();
    for (int c = 0; c < 2; ++c) {
      T(c, c) = -1, T(c, 2 + c) = 1;          // e1 = u_j - u_i
      T(2 + c, c) = -1, T(2 + c, 4 + c) = 1;  // e2 = u_k - u_i
    }
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    M(0, 3) = M(3, 0) = 1;
    M(1, 2) = M(2, 1) = -1;
    for (int k = 0; k < 2; ++k)
      q[static_cast<size_t>(k)] = T.transpose() * (0.5 * (Eigen::Matrix4d::Identity() + (k == 0 ? 1.0 : -1.0) * M)) * T;
    return q;
  }();
  const MatrixX3i& F = E_.faces();
  const Eigen::VectorXd& A2 = E_.face_area2();
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const int i = F(t, 0), j = F(t, 1), k = F(t, 2);
    const double ax = u[2 * j] - u[2 * i], ay = u[2 * j + 1] - u[2 * i + 1];
    const double bx = u[2 * k] - u[2 * i], by = u[2 * k + 1] - u[2 * i + 1];
    const double ct = 3 * (1 - alpha) / A2[t];
    const double D = ax * by - ay * bx, x = D / A2[t];
    // f(D) = ct (D - 2A)^2 (+ the barrier): f'' grad D grad D^T + f' times the determinant's Hessian,
    // of which only the positive part |f'| P_sign(f') is kept (Projected), or all of it, f' (P+ - P-)
    // (Exact).
    double w = 2 * ct, kappa = 2 * ct * (D - A2[t]);
    if (barrier_x0 > 0 && x < barrier_x0 && x > 0) {
      const FoldBarrier::Term phi = FoldBarrier::term(D, A2[t], barrier_x0, shape);
      w += phi.d2;
      kappa += phi.d1;
    }
    if (w == 0 && kappa == 0) continue;
    const double g[6] = {-by + ay, bx - ax, by, -bx, -ay, ax};  // grad D in (i, j, k)
    const Eigen::Matrix<double, 6, 6>& q = Q[kappa >= 0 ? 0 : 1];
    const Eigen::Matrix<double, 6, 6>& other = Q[kappa >= 0 ? 1 : 0];
    const double ak = std::abs(kappa), ao = exact ? ak : 0.0;
    const int* slot = &face_slot_[static_cast<size_t>(t) * num_lower<6>];
    for (int r = 0; r < 6; ++r) {
      const double wr = w * g[r];
      for (int c = 0; c <= r; ++c) h[*slot++] += wr * g[c] + ak * q(r, c) - ao * other(r, c);
    }
  }
}

}  // namespace unfurl
