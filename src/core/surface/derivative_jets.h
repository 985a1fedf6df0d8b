#pragma once
/// A surface known by its partial derivatives at a point (x, x_u, x_v, x_uu, x_uv, x_vv) evaluated on
/// jets: x(u(s,t), v(s,t)) to second order by the chain rule, for surfaces that are not written over
/// jets (B-spline evaluation, Open CASCADE).
#include "core/surface/parametric_surface.h"

namespace unfurl {

/// The jets of x at (u, v) given its derivatives d at (u.f, v.f).
inline JetPoint compose_derivatives(const SurfaceDerivatives& d, const Jet& u, const Jet& v) {
  JetPoint out;
  for (int k = 0; k < 3; ++k) {
    const double xu = d.xu[k], xv = d.xv[k], xuu = d.xuu[k], xuv = d.xuv[k], xvv = d.xvv[k];
    out[static_cast<size_t>(k)] =
        Jet(d.x[k], xu * u.fu + xv * v.fu, xu * u.fv + xv * v.fv,
            xuu * u.fu * u.fu + 2 * xuv * u.fu * v.fu + xvv * v.fu * v.fu + xu * u.fuu + xv * v.fuu,
            xuu * u.fu * u.fv + xuv * (u.fu * v.fv + u.fv * v.fu) + xvv * v.fu * v.fv + xu * u.fuv + xv * v.fuv,
            xuu * u.fv * u.fv + 2 * xuv * u.fv * v.fv + xvv * v.fv * v.fv + xu * u.fvv + xv * v.fvv);
  }
  return out;
}

}  // namespace unfurl
