#include "core/surface/regular_samples.h"

#include <Eigen/Geometry>
#include <sstream>

#include "core/error.h"

namespace unfurl {

std::optional<SingularSample> first_singular_sample(const ParametricSurface& s, int nu, int nv) {
  const ParamDomain d = s.domain();
  const Eigen::VectorXd us = Eigen::VectorXd::LinSpaced(nu, d.u0, d.u1);
  const Eigen::VectorXd vs = Eigen::VectorXd::LinSpaced(nv, d.v0, d.v1);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const SurfaceDerivatives x = s.derivatives(us[i], vs[j]);
      const std::pair<const char*, const Eigen::Vector3d*> parts[] = {
          {"x", &x.x}, {"x_u", &x.xu}, {"x_v", &x.xv}, {"x_uu", &x.xuu}, {"x_uv", &x.xuv}, {"x_vv", &x.xvv}};
      for (const auto& [name, value] : parts)
        if (!value->allFinite()) return SingularSample{i, j, us[i], vs[j], std::string(name) + " is not finite"};
      const double n = x.xu.cross(x.xv).norm();
      if (!(n > 1e-10 * x.xu.norm() * x.xv.norm()) || n == 0)
        return SingularSample{i, j, us[i], vs[j],
                              x.xu.norm() == 0 || x.xv.norm() == 0
                                  ? std::string(x.xu.norm() == 0 ? "x_u" : "x_v") + " = 0, so the normal x_u x x_v vanishes"
                                  : "x_u and x_v are parallel, so the normal x_u x x_v vanishes"};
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
