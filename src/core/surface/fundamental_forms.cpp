#include "core/surface/fundamental_forms.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/surface/surface_normal.h"

namespace unfurl {

FundamentalForms fundamental_forms(const SurfaceDerivatives& d) {
  const Eigen::Vector3d n = d.xu.cross(d.xv).normalized();
  FundamentalForms f;
  f.E = d.xu.dot(d.xu);
  f.F = d.xu.dot(d.xv);
  f.G = d.xv.dot(d.xv);
  f.L = d.xuu.dot(n);
  f.M = d.xuv.dot(n);
  f.N = d.xvv.dot(n);
  return f;
}

FundamentalForms fundamental_forms(const ParametricSurface& s, double u, double v) {
  const Eigen::Vector2d q = regular_parameter(s, u, v);
  return fundamental_forms(s.derivatives(q.x(), q.y()));
}

double gaussian_curvature(const FundamentalForms& f) {
  return (f.L * f.N - f.M * f.M) / (f.E * f.G - f.F * f.F);
}

double mean_curvature(const FundamentalForms& f) {
  return (f.E * f.N + f.G * f.L - 2 * f.F * f.M) / (2 * (f.E * f.G - f.F * f.F));
}

Eigen::Vector2d principal_curvatures(const FundamentalForms& f) {
  const double H = mean_curvature(f);
  const double K = gaussian_curvature(f);
  const double disc = std::sqrt(std::max(0.0, H * H - K));
  return {H + disc, H - disc};
}

PointClass classify_point(const FundamentalForms& f, double tol) {
  const Eigen::Vector2d k = principal_curvatures(f);
  const double kmax = std::max(std::abs(k[0]), std::abs(k[1])), kmin = std::min(std::abs(k[0]), std::abs(k[1]));
  if (!(kmax > tol)) return PointClass::Flat;
  if (kmin <= tol * kmax) return PointClass::Parabolic;
  return gaussian_curvature(f) > 0 ? PointClass::Elliptic : PointClass::Hyperbolic;
}

const char* to_string(PointClass c) {
  switch (c) {
    case PointClass::Elliptic: return "elliptic";
    case PointClass::Hyperbolic: return "hyperbolic";
    case PointClass::Parabolic: return "parabolic";
    case PointClass::Flat: return "flat";
  }
  return "?";
}

}  // namespace unfurl
