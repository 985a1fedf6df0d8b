#include "core/surface/surface_normal.h"

#include <Eigen/Geometry>
#include <cmath>

namespace unfurl {

namespace {
bool is_regular(const SurfaceDerivatives& d) {
  const double cross = d.xu.cross(d.xv).norm();
  const double scale = d.xu.norm() * d.xv.norm();
  return std::isfinite(cross) && cross > 1e-10 * scale && scale > 0;
}
}  // namespace

Eigen::Vector2d regular_parameter(const ParametricSurface& s, double u, double v) {
  if (is_regular(s.derivatives(u, v))) return {u, v};
  const ParamDomain dom = s.domain();
  const Eigen::Vector2d centre(0.5 * (dom.u0 + dom.u1), 0.5 * (dom.v0 + dom.v1));
  const Eigen::Vector2d p(u, v);
  const Eigen::Vector2d to_centre = centre - p;
  for (double t = 1e-7; t < 0.5; t *= 4) {
    const Eigen::Vector2d q = p + t * to_centre;
    if (is_regular(s.derivatives(q.x(), q.y()))) return q;
  }
  return centre;
}

Eigen::Vector3d unit_normal(const ParametricSurface& s, double u, double v) {
  const Eigen::Vector2d q = regular_parameter(s, u, v);
  const SurfaceDerivatives d = s.derivatives(q.x(), q.y());
  return d.xu.cross(d.xv).normalized();
}

}  // namespace unfurl
