#pragma once
/// The parametric surface x(u,v) of the Bennis domain (Bennis et al. 1991, section 2: C2,
/// isoparametrics nowhere tangent) and its local differential geometry.
/// Conventions: millimetres; the curves C_i. are u = u_i (index j runs along them), C_.j are v = v_j.
/// For surfaces of revolution u is the angle around the axis (C_i. are meridians) and v runs along
/// the profile (C_.j are parallels).
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "core/surface/jet.h"

namespace unfurl {

/// A point of the surface with exact derivatives: x, x_u, x_v, x_uu, x_uv, x_vv (#3 each).
struct SurfaceDerivatives {
  Eigen::Vector3d x, xu, xv, xuu, xuv, xvv;
};

/// The rectangle [u0,u1] x [v0,v1] of parameters and which directions close on themselves.
struct ParamDomain {
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
  bool periodic_u = false;  ///< x(u0, v) == x(u1, v)
  bool periodic_v = false;  ///< x(u, v0) == x(u, v1)
};

using JetPoint = std::array<Jet, 3>;

/// A C2 parametric surface written once as a formula over Jets; derivatives come out exact.
class ParametricSurface {
 public:
  virtual ~ParametricSurface() = default;
  /// Built-in name ("cone", "shoe-last", ...) or a user label.
  virtual std::string name() const = 0;
  virtual ParamDomain domain() const = 0;
  /// x(u,v) evaluated on jets: implement once, get position and all derivatives to second order.
  virtual JetPoint eval(const Jet& u, const Jet& v) const = 0;

  /// Position x(u,v) in millimetres.
  Eigen::Vector3d position(double u, double v) const;
  /// x and its first and second partial derivatives at (u,v).
  SurfaceDerivatives derivatives(double u, double v) const;
};

using SurfacePtr = std::shared_ptr<const ParametricSurface>;

}  // namespace unfurl
