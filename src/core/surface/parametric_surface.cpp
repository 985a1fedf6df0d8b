#include "core/surface/parametric_surface.h"

namespace unfurl {

Eigen::Vector3d ParametricSurface::position(double u, double v) const {
  const JetPoint p = eval(Jet(u), Jet(v));
  return {p[0].f, p[1].f, p[2].f};
}

SurfaceDerivatives ParametricSurface::derivatives(double u, double v) const {
  const JetPoint p = eval(Jet::var_u(u), Jet::var_v(v));
  SurfaceDerivatives d;
  for (int k = 0; k < 3; ++k) {
    d.x[k] = p[k].f;
    d.xu[k] = p[k].fu;
    d.xv[k] = p[k].fv;
    d.xuu[k] = p[k].fuu;
    d.xuv[k] = p[k].fuv;
    d.xvv[k] = p[k].fvv;
  }
  return d;
}

}  // namespace unfurl
