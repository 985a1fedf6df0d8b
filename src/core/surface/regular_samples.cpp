#include "core/surface/regular_samples.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace unfurl {

std::optional<SingularSample> first_singular_sample(const ParametricSurface& s, int nu, int nv) {
  const ParamDomain d = s.domain();
  const Eigen::VectorXd us = Eigen::VectorXd::LinSpaced(nu, d.u0, d.u1);
  const Eigen::VectorXd vs = Eigen::VectorXd::LinSpaced(nv, d.v0, d.v1);
  // The surface's own scale of x_u and x_v (their largest lengths on a 17 x 17 sampling): a
  // derivative that vanishes against it collapses a parameter line (a pole, an apex), however its
  // length compares with the other derivative's.
  double su = 0, sv = 0;
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 16; ++j) {
      const SurfaceDerivatives x = s.derivatives(d.u0 + (d.u1 - d.u0) * i / 16, d.v0 + (d.v1 - d.v0) * j / 16);
      if (std::isfinite(x.xu.norm())) su = std::max(su, x.xu.norm());
      if (std::isfinite(x.xv.norm())) sv = std::max(sv, x.xv.norm());
    }
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const SurfaceDerivatives x = s.derivatives(us[i], vs[j]);
      const std::pair<const char*, const Eigen::Vector3d*> parts[] = {
          {"x", &x.x}, {"x_u", &x.xu}, {"x_v", &x.xv}, {"x_uu", &x.xuu}, {"x_uv", &x.xuv}, {"x_vv", &x.xvv}};
      for (const auto& [name, value] : parts)
        if (!value->allFinite()) return SingularSample{i, j, us[i], vs[j], std::string(name) + " is not finite"};
      const double lu = x.xu.norm(), lv = x.xv.norm(), n = x.xu.cross(x.xv).norm();
      if (lu <= 1e-10 * su || lv <= 1e-10 * sv)
        return SingularSample{i, j, us[i], vs[j],
                              std::string(lu <= 1e-10 * su ? "x_u" : "x_v") + " = 0, so the normal x_u x x_v vanishes"};
      if (!(n > 1e-10 * lu * lv))
        return SingularSample{i, j, us[i], vs[j], "x_u and x_v are parallel, so the normal x_u x x_v vanishes"};
    }
  return std::nullopt;
}

void require_regular_samples(const ParametricSurface& s, int nu, int nv) {
  const auto bad = first_singular_sample(s, nu, nv);
  if (!bad) return;
  std::ostringstream os;
  os << "singular at u=" << bad->u << ", v=" << bad->v << " (sample " << bad->i << ", " << bad->j << "): " << bad->reason
     << "; choose a domain without it";
  throw InvalidInput(error_message(s.name(), os.str()));
}

}  // namespace unfurl
