#pragma once
/// The further elementary functions of jets that formula surfaces use (core/surface/formula/):
/// integer and real powers, tan, the inverse trigonometric and hyperbolic functions, atan2 and abs,
/// each by the chain rule to second order, as jet.h does for sin, cos, exp, log and sqrt.
#include <cmath>

#include "core/surface/jet.h"

namespace unfurl {

/// a^n for an integer n, exact for a <= 0 too (n < 0 needs a != 0); a^1 at 0 stays finite.
inline Jet pow_int(const Jet& a, int n) {
  auto ipow = [](double x, int k) {  // k >= 0 by repeated squaring
    double r = 1;
    for (; k > 0; k >>= 1, x *= x)
      if (k & 1) r *= x;
    return r;
  };
  auto p = [&](int k) { return k >= 0 ? ipow(a.f, k) : 1 / ipow(a.f, -k); };
  const double d = n;
  return chain(a, p(n), n == 0 ? 0 : d * p(n - 1), n == 0 || n == 1 ? 0 : d * (d - 1) * p(n - 2));
}
/// a^b for jets in both: exp(b log a), a > 0.
inline Jet pow(const Jet& a, const Jet& b) { return exp(b * log(a)); }
inline Jet tan(const Jet& a) {
  const double t = std::tan(a.f), s = 1 + t * t;  // sec^2
  return chain(a, t, s, 2 * t * s);
}
inline Jet asin(const Jet& a) {
  const double r = 1 / std::sqrt(1 - a.f * a.f);
  return chain(a, std::asin(a.f), r, a.f * r * r * r);
}
inline Jet acos(const Jet& a) {
  const double r = 1 / std::sqrt(1 - a.f * a.f);
  return chain(a, std::acos(a.f), -r, -a.f * r * r * r);
}
inline Jet atan(const Jet& a) {
  const double r = 1 / (1 + a.f * a.f);
  return chain(a, std::atan(a.f), r, -2 * a.f * r * r);
}
/// atan2(y, x), the angle of (x, y): its derivative is (x dy - y dx) / (x^2 + y^2).
inline Jet atan2(const Jet& y, const Jet& x) {
  const double q = x.f * x.f + y.f * y.f;
  const double gy = x.f / q, gx = -y.f / q;                                      // d/dy, d/dx
  const double gyy = -2 * x.f * y.f / (q * q), gxx = 2 * x.f * y.f / (q * q);    // second
  const double gxy = (y.f * y.f - x.f * x.f) / (q * q);
  auto second = [&](double ya, double yb, double xa, double xb) {
    return gyy * ya * yb + gxy * (ya * xb + xa * yb) + gxx * xa * xb;
  };
  return {std::atan2(y.f, x.f),
          gy * y.fu + gx * x.fu,
          gy * y.fv + gx * x.fv,
          second(y.fu, y.fu, x.fu, x.fu) + gy * y.fuu + gx * x.fuu,
          second(y.fu, y.fv, x.fu, x.fv) + gy * y.fuv + gx * x.fuv,
          second(y.fv, y.fv, x.fv, x.fv) + gy * y.fvv + gx * x.fvv};
}
inline Jet sinh(const Jet& a) { return chain(a, std::sinh(a.f), std::cosh(a.f), std::sinh(a.f)); }
inline Jet cosh(const Jet& a) { return chain(a, std::cosh(a.f), std::sinh(a.f), std::cosh(a.f)); }
inline Jet tanh(const Jet& a) {
  const double t = std::tanh(a.f), s = 1 - t * t;
  return chain(a, t, s, -2 * t * s);
}
/// |a| with the derivative sign(a) a' and no second-order term; at a = 0 the derivatives are 0, the
/// mean of the two one-sided ones (what a central difference gives).
inline Jet abs(const Jet& a) {
  const double s = a.f > 0 ? 1 : (a.f < 0 ? -1 : 0);
  return chain(a, std::abs(a.f), s, 0);
}

}  // namespace unfurl
