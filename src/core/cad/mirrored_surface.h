#pragma once
/// A surface with its u parameter run backwards over the same domain: y(u, v) = x(u0 + u1 - u, v),
/// so y_u = -x_u and the normal y_u x y_v = -(x_u x x_v). A face whose orientation is reversed
/// against its surface (Open CASCADE's TopAbs_REVERSED: the solid's outside is on the side of
/// -x_u x x_v) becomes a parametric surface whose normal points out of the solid, so its grid's
/// triangles (oriented by x_u x x_v, Bennis et al. 1991, section 2.1) and its flattened pieces are
/// seen from outside. Derivatives stay exact: the jets carry the reflection (Azariadis and Sapidis
/// 2005, eqs. 1-8, are invariant under it but for the signs of the u derivatives).
#include <string>
#include <utility>

#include "core/surface/parametric_surface.h"

namespace unfurl {

class MirroredUSurface : public ParametricSurface {
 public:
  explicit MirroredUSurface(SurfacePtr inner) : inner_(std::move(inner)), domain_(inner_->domain()) {}
  std::string name() const override { return inner_->name(); }
  ParamDomain domain() const override { return domain_; }
  JetPoint eval(const Jet& u, const Jet& v) const override { return inner_->eval(mirror(u), v); }
  /// The parameter of the inner surface at `u` (the map is its own inverse).
  double mirror(double u) const { return domain_.u0 + domain_.u1 - u; }
  Jet mirror(const Jet& u) const { return Jet(domain_.u0 + domain_.u1) - u; }
  const ParametricSurface& inner() const { return *inner_; }

 private:
  SurfacePtr inner_;
  ParamDomain domain_;
};

}  // namespace unfurl
