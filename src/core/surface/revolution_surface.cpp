#include "core/surface/revolution_surface.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "core/error.h"

namespace unfurl {

ProfileDerivatives profile_derivatives(const Profile& p, double t) {
  const Jet tt = Jet::var_u(t);
  const Jet r = p.r(tt), z = p.z(tt);
  return {r.f, r.fu, r.fuu, z.f, z.fu, z.fuu};
}

double revolution_developability_residual(const Profile& p, double t) {
  const ProfileDerivatives d = profile_derivatives(p, t);
  const double s1 = std::hypot(d.r1, d.z1);           // ds/dt
  const double s2 = (d.r1 * d.r2 + d.z1 * d.z2) / s1;  // d2s/dt2
  return (d.r2 * s1 - d.r1 * s2) / (s1 * s1 * s1);    // d2r/ds2
}

RevolutionSurface::RevolutionSurface(std::string name, Profile profile, double angle0, double angle1)
    : name_(std::move(name)), profile_(std::move(profile)), angle0_(angle0), angle1_(angle1) {
  if (!profile_.r || !profile_.z) throw InvalidInput(error_message(name_, "profile functions r(t), z(t) are required"));
  if (!(profile_.t1 > profile_.t0)) throw InvalidInput(error_message(name_, "profile range t1 must exceed t0"));
  if (!(angle1_ > angle0_)) throw InvalidInput(error_message(name_, "angle range must be increasing"));
}

ParamDomain RevolutionSurface::domain() const {
  ParamDomain d{angle0_, angle1_, profile_.t0, profile_.t1, false, false};
  d.periodic_u = std::abs((angle1_ - angle0_) - 2 * std::numbers::pi) < 1e-12;
  const ProfileDerivatives a = profile_derivatives(profile_, profile_.t0);
  const ProfileDerivatives b = profile_derivatives(profile_, profile_.t1);
  const double scale = std::abs(a.r) + std::abs(a.z) + std::abs(b.r) + std::abs(b.z) + 1e-300;
  d.periodic_v = std::abs(a.r - b.r) + std::abs(a.z - b.z) < 1e-12 * scale;
  return d;
}

JetPoint RevolutionSurface::eval(const Jet& u, const Jet& v) const {
  const Jet r = profile_.r(v);
  return {r * cos(u), r * sin(u), profile_.z(v)};
}

}  // namespace unfurl
