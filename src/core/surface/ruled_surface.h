#pragma once
/// Ruled surface x(u,v) = n(u) + v q(u) (Azariadis and Sapidis 2005, eq. 10): a directrix n(u) and
/// a generatrix direction q(u), both C2, written over jets so the derivatives are exact; and the
/// developability test of Theorem 2, [n', q, q'] = 0 along each ruling.
#include <functional>
#include <string>

#include "core/surface/parametric_surface.h"

namespace unfurl {

/// A curve or vector field of one parameter, written once over jets (only the u slot of the jet is
/// used: f, f_u, f_uu give the value and its first and second derivative).
using CurveFn = std::function<JetPoint(const Jet&)>;

/// The two functions of eq. 10 and the parameter rectangle: u along the directrix, v along the
/// rulings (so the curves C_.j, v = v_j, are translates of the directrix and C_i. are rulings).
struct RuledDefinition {
  CurveFn directrix;   ///< n(u), mm
  CurveFn generatrix;  ///< q(u), dimensionless direction (need not be unit)
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
};

/// The scalar triple product [n'(u), q(u), q'(u)] of Theorem 2 and the same value divided by
/// |n'| |q| |q'| (the product of the sines of the angles between the three vectors; 0 when any of
/// them vanishes, e.g. a cylinder's q' = 0 or a cone's n' = 0). The surface is developable along the
/// ruling at u iff it is zero; then K = 0 on the whole ruling.
struct RuledResidual {
  double triple = 0;      ///< [n', q, q'], mm per unit u^2
  double normalised = 0;  ///< in [-1, 1]
};
RuledResidual ruled_developability_residual(const RuledDefinition& d, double u);

class RuledSurface : public ParametricSurface {
 public:
  /// Throws InvalidInput naming the surface if a function is missing or a range is empty.
  RuledSurface(std::string name, RuledDefinition def);
  std::string name() const override { return name_; }
  ParamDomain domain() const override;
  JetPoint eval(const Jet& u, const Jet& v) const override;
  const RuledDefinition& definition() const { return def_; }

 private:
  std::string name_;
  RuledDefinition def_;
};

}  // namespace unfurl
