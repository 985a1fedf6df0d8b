#include "core/cad/occt_surface.h"

#include "core/surface/derivative_jets.h"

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
  auto vec = [](const gp_XYZ& a) { return Eigen::Vector3d(a.X(), a.Y(), a.Z()); };
  return compose_derivatives({vec(p.XYZ()), vec(du.XYZ()), vec(dv.XYZ()), vec(duu.XYZ()), vec(duv.XYZ()), vec(dvv.XYZ())},
                             u, v);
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
