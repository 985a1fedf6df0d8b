#include "core/surface/bspline_surface.h"

#include <algorithm>
#include <array>
#include <utility>

#include "core/error.h"
#include "core/surface/derivative_jets.h"

namespace unfurl {
namespace {

constexpr int kMaxDegree = 25;  // Open CASCADE's limit

/// The knot span index of t (A2.1): U[s] <= t < U[s+1], p <= s <= n, t clamped to [U[p], U[n+1]].
int find_span(int n, int p, double t, const std::vector<double>& U) {
  if (t >= U[static_cast<size_t>(n + 1)]) return n;
  if (t <= U[static_cast<size_t>(p)]) return p;
  int lo = p, hi = n + 1;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (t < U[static_cast<size_t>(mid)]) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return lo;
}

using Basis = std::array<std::array<double, kMaxDegree + 1>, 3>;

/// The non-zero basis functions of degree p on span s and their first two derivatives at t (A2.3).
void basis_derivatives(int s, double t, int p, const std::vector<double>& U, Basis& ders) {
  // Written before read; left uninitialised (zeroing 26 x 26 doubles per call would cost more than the
  // evaluation of a bicubic patch).
  std::array<std::array<double, kMaxDegree + 1>, kMaxDegree + 1> ndu;  // NOLINT
  std::array<double, kMaxDegree + 1> left, right;                     // NOLINT
  ndu[0][0] = 1;
  for (int j = 1; j <= p; ++j) {
    left[static_cast<size_t>(j)] = t - U[static_cast<size_t>(s + 1 - j)];
    right[static_cast<size_t>(j)] = U[static_cast<size_t>(s + j)] - t;
    double saved = 0;
    for (int r = 0; r < j; ++r) {
      ndu[static_cast<size_t>(j)][static_cast<size_t>(r)] = right[static_cast<size_t>(r + 1)] + left[static_cast<size_t>(j - r)];
      const double temp = ndu[static_cast<size_t>(r)][static_cast<size_t>(j - 1)] / ndu[static_cast<size_t>(j)][static_cast<size_t>(r)];
      ndu[static_cast<size_t>(r)][static_cast<size_t>(j)] = saved + right[static_cast<size_t>(r + 1)] * temp;
      saved = left[static_cast<size_t>(j - r)] * temp;
    }
    ndu[static_cast<size_t>(j)][static_cast<size_t>(j)] = saved;
  }
  for (int j = 0; j <= p; ++j) ders[0][static_cast<size_t>(j)] = ndu[static_cast<size_t>(j)][static_cast<size_t>(p)];
  std::array<std::array<double, kMaxDegree + 1>, 2> a;  // NOLINT: written before read
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1;
    for (int k = 1; k <= 2; ++k) {
      double dd = 0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[static_cast<size_t>(s2)][0] = a[static_cast<size_t>(s1)][0] / ndu[static_cast<size_t>(pk + 1)][static_cast<size_t>(rk)];
        dd = a[static_cast<size_t>(s2)][0] * ndu[static_cast<size_t>(rk)][static_cast<size_t>(pk)];
      }
      const int j1 = rk >= -1 ? 1 : -rk, j2 = r - 1 <= pk ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[static_cast<size_t>(s2)][static_cast<size_t>(j)] =
            (a[static_cast<size_t>(s1)][static_cast<size_t>(j)] - a[static_cast<size_t>(s1)][static_cast<size_t>(j - 1)]) /
            ndu[static_cast<size_t>(pk + 1)][static_cast<size_t>(rk + j)];
        dd += a[static_cast<size_t>(s2)][static_cast<size_t>(j)] * ndu[static_cast<size_t>(rk + j)][static_cast<size_t>(pk)];
      }
      if (r <= pk) {
        a[static_cast<size_t>(s2)][static_cast<size_t>(k)] = -a[static_cast<size_t>(s1)][static_cast<size_t>(k - 1)] /
                                                             ndu[static_cast<size_t>(pk + 1)][static_cast<size_t>(r)];
        dd += a[static_cast<size_t>(s2)][static_cast<size_t>(k)] * ndu[static_cast<size_t>(r)][static_cast<size_t>(pk)];
      }
      ders[static_cast<size_t>(k)][static_cast<size_t>(r)] = dd;
      std::swap(s1, s2);
    }
  }
  double f = p;
  for (int k = 1; k <= 2; ++k) {
    for (int j = 0; j <= p; ++j) ders[static_cast<size_t>(k)][static_cast<size_t>(j)] *= f;
    f *= p - k;
  }
}

void check_knots(const std::string& name, const char* which, const std::vector<double>& U, int poles, int degree) {
  if (degree < 1 || degree > kMaxDegree)
    throw InvalidInput(error_message(name, std::string("degree in ") + which + " is " + std::to_string(degree) + ", not 1 to 25"));
  if (static_cast<int>(U.size()) != poles + degree + 1)
    throw InvalidInput(error_message(name, std::string(which) + ": " + std::to_string(U.size()) + " knots for " +
                                               std::to_string(poles) + " poles of degree " + std::to_string(degree) +
                                               " (need poles + degree + 1)"));
  if (!std::is_sorted(U.begin(), U.end()) || !(U[static_cast<size_t>(poles)] > U[static_cast<size_t>(degree)]))
    throw InvalidInput(error_message(name, std::string(which) + ": the knots decrease or span nothing"));
}

}  // namespace

BSplineSurface::BSplineSurface(std::string name, BSplineSurfaceData data, ParamDomain domain)
    : name_(std::move(name)), d_(std::move(data)), domain_(domain) {
  check_knots(name_, "u", d_.knots_u, d_.poles_u, d_.degree_u);
  check_knots(name_, "v", d_.knots_v, d_.poles_v, d_.degree_v);
  const Eigen::Index n = static_cast<Eigen::Index>(d_.poles_u) * d_.poles_v;
  if (d_.poles.rows() != n) throw InvalidInput(error_message(name_, "the pole array is not poles_u x poles_v"));
  rational_ = d_.weights.size() > 0;
  if (rational_ && (d_.weights.size() != n || !(d_.weights.array() > 0).all()))
    throw InvalidInput(error_message(name_, "weights: one positive weight per pole is needed"));
  pw_.resize(n, 4);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double w = rational_ ? d_.weights[k] : 1.0;
    pw_.row(k) << w * d_.poles(k, 0), w * d_.poles(k, 1), w * d_.poles(k, 2), w;
  }
}

SurfaceDerivatives BSplineSurface::evaluate(double u, double v) const {
  const int p = d_.degree_u, q = d_.degree_v;
  const int su = find_span(d_.poles_u - 1, p, u, d_.knots_u), sv = find_span(d_.poles_v - 1, q, v, d_.knots_v);
  const double uc = std::clamp(u, d_.knots_u[static_cast<size_t>(p)], d_.knots_u[static_cast<size_t>(d_.poles_u)]);
  const double vc = std::clamp(v, d_.knots_v[static_cast<size_t>(q)], d_.knots_v[static_cast<size_t>(d_.poles_v)]);
  Basis Nu, Nv;
  basis_derivatives(su, uc, p, d_.knots_u, Nu);
  basis_derivatives(sv, vc, q, d_.knots_v, Nv);
  // A[k][l] = d^(k+l) / du^k dv^l of the homogeneous surface, k + l <= 2.
  Eigen::Vector4d A[3][3];
  for (auto& row : A)
    for (auto& x : row) x.setZero();
  for (int i = 0; i <= p; ++i) {
    Eigen::Vector4d t[3] = {Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
    const Eigen::Index base = static_cast<Eigen::Index>(su - p + i) * d_.poles_v + (sv - q);
    for (int j = 0; j <= q; ++j) {
      const Eigen::Vector4d P = pw_.row(base + j).transpose();
      for (int l = 0; l <= 2; ++l) t[l] += Nv[static_cast<size_t>(l)][static_cast<size_t>(j)] * P;
    }
    for (int k = 0; k <= 2; ++k)
      for (int l = 0; l <= 2 - k; ++l) A[k][l] += Nu[static_cast<size_t>(k)][static_cast<size_t>(i)] * t[l];
  }
  // The rational surface's derivatives from the homogeneous ones (A4.4): S = A / w.
  Eigen::Vector3d S[3][3];
  const int binom[3][3] = {{1, 0, 0}, {1, 1, 0}, {1, 2, 1}};
  for (int k = 0; k <= 2; ++k)
    for (int l = 0; l <= 2 - k; ++l) {
      Eigen::Vector3d x = A[k][l].head<3>();
      for (int j = 1; j <= l; ++j) x -= binom[l][j] * A[0][j][3] * S[k][l - j];
      for (int i = 1; i <= k; ++i) {
        x -= binom[k][i] * A[i][0][3] * S[k - i][l];
        for (int j = 1; j <= l; ++j) x -= binom[k][i] * binom[l][j] * A[i][j][3] * S[k - i][l - j];
      }
      S[k][l] = x / A[0][0][3];
    }
  return {S[0][0], S[1][0], S[0][1], S[2][0], S[1][1], S[0][2]};
}

JetPoint BSplineSurface::eval(const Jet& u, const Jet& v) const { return compose_derivatives(evaluate(u.f, v.f), u, v); }

}  // namespace unfurl
