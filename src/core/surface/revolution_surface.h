#pragma once
/// Surface of revolution about the z axis from a meridian profile (r(t), z(t)):
/// x(u,v) = (r(v) cos u, r(v) sin u, z(v)), u the angle (C_i. are meridians), v = t the profile
/// parameter (C_.j are parallels). Azariadis and Sapidis 2005 eq. 13 with the roles of u and v swapped
/// to follow the Bennis grid convention.
#include <functional>
#include <string>

#include "core/surface/parametric_surface.h"

namespace unfurl {

/// A meridian profile: r(t) >= 0 (distance to the axis) and z(t), both C2, in millimetres.
struct Profile {
  std::function<Jet(const Jet&)> r;
  std::function<Jet(const Jet&)> z;
  double t0 = 0, t1 = 1;
};

/// r(t) of a profile's value, first and second derivative at t.
struct ProfileDerivatives {
  double r, r1, r2, z, z1, z2;
};
ProfileDerivatives profile_derivatives(const Profile& p, double t);

/// Second derivative of r with respect to the meridian's arc length s: the revolved surface is
/// developable iff it vanishes (Azariadis and Sapidis 2005, Theorem 3), and K = -r_ss / r (eq. 18).
double revolution_developability_residual(const Profile& p, double t);

class RevolutionSurface : public ParametricSurface {
 public:
  /// `angle0`, `angle1` in radians; a full turn (angle1 - angle0 = 2 pi) is periodic in u.
  RevolutionSurface(std::string name, Profile profile, double angle0 = 0, double angle1 = 2 * 3.14159265358979323846);
  std::string name() const override { return name_; }
  ParamDomain domain() const override;
  JetPoint eval(const Jet& u, const Jet& v) const override;
  const Profile& profile() const { return profile_; }

 private:
  std::string name_;
  Profile profile_;
  double angle0_, angle1_;
};

}  // namespace unfurl
