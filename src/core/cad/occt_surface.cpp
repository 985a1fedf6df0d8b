#include "core/cad/occt_surface.h"

#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#include <utility>

namespace unfurl {

OcctSurface::OcctSurface(std::string name, opencascade::handle<Geom_Surface> s, ParamDomain domain)
    : name_(std::move(name)), surface_(std::move(s)), domain_(domain) {}

JetPoint OcctSurface::eval(const Jet& u, const Jet& v) const {
  gp_Pnt p;
  const bool constant = u.fu == 0 && u.fv == 0 && v.fu == 0 && v.fv == 0 && u.fuu == 0 && u.fuv == 0 &&
                        u.fvv == 0 && v.fuu == 0 && v.fuv == 0 && v.fvv == 0;
  if (constant) {
    surface_->D0(u.f, v.f, p);
    return {Jet(p.X()), Jet(p.Y()), Jet(p.Z())};
  }
  gp_Vec du, dv, duu, dvv, duv;
  surface_->D2(u.f, v.f, p, du, dv, duu, dvv, duv);
  JetPoint out;
  for (int k = 0; k < 3; ++k) {
    const double x = p.Coord(k + 1), xu = du.Coord(k + 1), xv = dv.Coord(k + 1);
    const double xuu = duu.Coord(k + 1), xuv = duv.Coord(k + 1), xvv = dvv.Coord(k + 1);
    // x(u(s,t), v(s,t)) to second order in (s,t): the chain rule with the jets' own derivatives.
    out[static_cast<size_t>(k)] =
        Jet(x, xu * u.fu + xv * v.fu, xu * u.fv + xv * v.fv,
            xuu * u.fu * u.fu + 2 * xuv * u.fu * v.fu + xvv * v.fu * v.fu + xu * u.fuu + xv * v.fuu,
            xuu * u.fu * u.fv + xuv * (u.fu * v.fv + u.fv * v.fu) + xvv * v.fu * v.fv + xu * u.fuv + xv * v.fuv,
            xuu * u.fv * u.fv + 2 * xuv * u.fv * v.fv + xvv * v.fv * v.fv + xu * u.fvv + xv * v.fvv);
  }
  return out;
}

std::string surface_kind(const opencascade::handle<Geom_Surface>& s) {
  const GeomAdaptor_Surface a(s);
  switch (a.GetType()) {
    case GeomAbs_Plane: return "plane";
    case GeomAbs_Cylinder: return "cylinder";
    case GeomAbs_Cone: return "cone";
    case GeomAbs_Sphere: return "sphere";
    case GeomAbs_Torus: return "torus";
    case GeomAbs_BezierSurface: return "Bezier";
    case GeomAbs_BSplineSurface: return a.BSpline()->IsURational() || a.BSpline()->IsVRational() ? "rational B-spline"
                                                                                                   : "B-spline";
    case GeomAbs_SurfaceOfRevolution: return "revolution";
    case GeomAbs_SurfaceOfExtrusion: return "extrusion";
    case GeomAbs_OffsetSurface: return "offset";
    default: return "other";
  }
}

}  // namespace unfurl
