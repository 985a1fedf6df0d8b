#include "core/surface/ruled_surface.h"

#include <Eigen/Geometry>
#include <utility>

#include "core/error.h"

namespace unfurl {

namespace {
// Value, first and second derivative of a one-parameter jet function at u.
void curve_derivatives(const CurveFn& c, double u, Eigen::Vector3d& d0, Eigen::Vector3d& d1) {
  const JetPoint p = c(Jet::var_u(u));
  for (int k = 0; k < 3; ++k) {
    d0[k] = p[static_cast<size_t>(k)].f;
    d1[k] = p[static_cast<size_t>(k)].fu;
  }
}
}  // namespace

RuledResidual ruled_developability_residual(const RuledDefinition& d, double u) {
  Eigen::Vector3d n, n1, q, q1;
  curve_derivatives(d.directrix, u, n, n1);
  curve_derivatives(d.generatrix, u, q, q1);
  RuledResidual r;
  r.triple = n1.dot(q.cross(q1));
  const double scale = n1.norm() * q.norm() * q1.norm();
  r.normalised = scale > 0 ? r.triple / scale : 0.0;
  return r;
}

RuledSurface::RuledSurface(std::string name, RuledDefinition def) : name_(std::move(name)), def_(std::move(def)) {
  if (!def_.directrix || !def_.generatrix)
    throw InvalidInput(error_message(name_, "directrix n(u) and generatrix q(u) are required"));
  if (!(def_.u1 > def_.u0) || !(def_.v1 > def_.v0))
    throw InvalidInput(error_message(name_, "parameter ranges must be increasing"));
}

ParamDomain RuledSurface::domain() const { return {def_.u0, def_.u1, def_.v0, def_.v1, false, false}; }

JetPoint RuledSurface::eval(const Jet& u, const Jet& v) const {
  const JetPoint n = def_.directrix(u), q = def_.generatrix(u);
  return {n[0] + v * q[0], n[1] + v * q[1], n[2] + v * q[2]};
}

}  // namespace unfurl
