#pragma once
/// An Open CASCADE surface (Geom_Surface: B-spline, rational NURBS, plane, cylinder, cone, sphere,
/// torus, revolution, extrusion, offset) as a ParametricSurface: position and exact first and second
/// partial derivatives from the surface's own D2, composed with the jets' derivatives by the chain
/// rule, so fundamental forms and curvatures are as exact as on the built-ins (Azariadis and
/// Sapidis 2005, eqs. 1-8). Includes Open CASCADE: used inside unfurl_cad and its tests only.
#include <Geom_Surface.hxx>
#include <Standard_Handle.hxx>
#include <string>

#include "core/surface/parametric_surface.h"

namespace unfurl {

class OcctSurface : public ParametricSurface {
 public:
  /// `s` evaluated on `domain` (a face's (u,v) bounds); `name` labels it in messages.
  OcctSurface(std::string name, opencascade::handle<Geom_Surface> s, ParamDomain domain);
  std::string name() const override { return name_; }
  ParamDomain domain() const override { return domain_; }
  JetPoint eval(const Jet& u, const Jet& v) const override;
  const opencascade::handle<Geom_Surface>& geom() const { return surface_; }

 private:
  std::string name_;
  opencascade::handle<Geom_Surface> surface_;
  ParamDomain domain_;
};

/// The surface type of `s` in words: "plane", "cylinder", "cone", "sphere", "torus", "B-spline",
/// "rational B-spline" (NURBS), "Bezier", "revolution", "extrusion", "offset" or "other".
std::string surface_kind(const opencascade::handle<Geom_Surface>& s);

}  // namespace unfurl
