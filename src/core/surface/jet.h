#pragma once
/// Second-order forward-mode automatic differentiation in two variables (u, v).
/// A Jet holds f, its gradient (f_u, f_v) and its Hessian (f_uu, f_uv, f_vv) at one point, so a
/// surface written once as a formula x(u,v) yields the exact first and second derivatives that the
/// fundamental forms need (Azariadis and Sapidis 2005, equations 2 and 5), without finite differences.
#include <cmath>

namespace unfurl {

struct Jet {
  double f = 0, fu = 0, fv = 0, fuu = 0, fuv = 0, fvv = 0;

  constexpr Jet() = default;
  constexpr Jet(double value) : f(value) {}  // NOLINT: constants promote implicitly
  constexpr Jet(double f_, double fu_, double fv_, double fuu_, double fuv_, double fvv_)
      : f(f_), fu(fu_), fv(fv_), fuu(fuu_), fuv(fuv_), fvv(fvv_) {}

  /// The independent variable u (gradient (1,0)) or v (gradient (0,1)) at a value.
  static constexpr Jet var_u(double u) { return {u, 1, 0, 0, 0, 0}; }
  static constexpr Jet var_v(double v) { return {v, 0, 1, 0, 0, 0}; }
};

/// g(f) for a scalar function g with derivatives g1 = g'(f), g2 = g''(f) (the chain rule to order 2).
constexpr Jet chain(const Jet& a, double g0, double g1, double g2) {
  return {g0,
          g1 * a.fu,
          g1 * a.fv,
          g2 * a.fu * a.fu + g1 * a.fuu,
          g2 * a.fu * a.fv + g1 * a.fuv,
          g2 * a.fv * a.fv + g1 * a.fvv};
}

constexpr Jet operator+(const Jet& a, const Jet& b) {
  return {a.f + b.f, a.fu + b.fu, a.fv + b.fv, a.fuu + b.fuu, a.fuv + b.fuv, a.fvv + b.fvv};
}
constexpr Jet operator-(const Jet& a, const Jet& b) {
  return {a.f - b.f, a.fu - b.fu, a.fv - b.fv, a.fuu - b.fuu, a.fuv - b.fuv, a.fvv - b.fvv};
}
constexpr Jet operator-(const Jet& a) { return {-a.f, -a.fu, -a.fv, -a.fuu, -a.fuv, -a.fvv}; }
constexpr Jet operator*(const Jet& a, const Jet& b) {
  return {a.f * b.f,
          a.fu * b.f + a.f * b.fu,
          a.fv * b.f + a.f * b.fv,
          a.fuu * b.f + 2 * a.fu * b.fu + a.f * b.fuu,
          a.fuv * b.f + a.fu * b.fv + a.fv * b.fu + a.f * b.fuv,
          a.fvv * b.f + 2 * a.fv * b.fv + a.f * b.fvv};
}
constexpr Jet reciprocal(const Jet& a) {
  const double r = 1.0 / a.f;
  return chain(a, r, -r * r, 2 * r * r * r);
}
constexpr Jet operator/(const Jet& a, const Jet& b) { return a * reciprocal(b); }
constexpr Jet& operator+=(Jet& a, const Jet& b) { return a = a + b; }
constexpr Jet& operator-=(Jet& a, const Jet& b) { return a = a - b; }
constexpr Jet& operator*=(Jet& a, const Jet& b) { return a = a * b; }

inline Jet sin(const Jet& a) { return chain(a, std::sin(a.f), std::cos(a.f), -std::sin(a.f)); }
inline Jet cos(const Jet& a) { return chain(a, std::cos(a.f), -std::sin(a.f), -std::cos(a.f)); }
inline Jet exp(const Jet& a) {
  const double e = std::exp(a.f);
  return chain(a, e, e, e);
}
inline Jet log(const Jet& a) { return chain(a, std::log(a.f), 1 / a.f, -1 / (a.f * a.f)); }
inline Jet sqrt(const Jet& a) {
  const double s = std::sqrt(a.f);
  return chain(a, s, 0.5 / s, -0.25 / (s * a.f));
}
/// a^p for a real exponent p (a > 0 unless p is a non-negative integer).
inline Jet pow(const Jet& a, double p) {
  return chain(a, std::pow(a.f, p), p * std::pow(a.f, p - 1), p * (p - 1) * std::pow(a.f, p - 2));
}
constexpr Jet square(const Jet& a) { return a * a; }

}  // namespace unfurl
