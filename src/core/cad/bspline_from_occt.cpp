#include "core/cad/bspline_from_occt.h"

#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/surface/bspline_surface.h"

namespace unfurl {

SurfacePtr bspline_from_occt(const std::string& name, const opencascade::handle<Geom_Surface>& s, const ParamDomain& d) {
  const GeomAdaptor_Surface a(s);
  if (a.GetType() != GeomAbs_BSplineSurface) return nullptr;
  const opencascade::handle<Geom_BSplineSurface> b = opencascade::handle<Geom_BSplineSurface>::DownCast(a.BSpline()->Copy());
  if (b.IsNull()) return nullptr;
  if (b->IsUPeriodic()) b->SetUNotPeriodic();
  if (b->IsVPeriodic()) b->SetVNotPeriodic();
  BSplineSurfaceData data;
  data.degree_u = b->UDegree();
  data.degree_v = b->VDegree();
  data.poles_u = b->NbUPoles();
  data.poles_v = b->NbVPoles();
  TColStd_Array1OfReal ku(1, data.poles_u + data.degree_u + 1), kv(1, data.poles_v + data.degree_v + 1);
  b->UKnotSequence(ku);
  b->VKnotSequence(kv);
  for (int k = ku.Lower(); k <= ku.Upper(); ++k) data.knots_u.push_back(ku(k));
  for (int k = kv.Lower(); k <= kv.Upper(); ++k) data.knots_v.push_back(kv(k));
  const double tol = 1e-12 * std::max(1.0, std::abs(d.u1) + std::abs(d.v1));
  if (d.u0 < data.knots_u[static_cast<size_t>(data.degree_u)] - tol ||
      d.u1 > data.knots_u[static_cast<size_t>(data.poles_u)] + tol ||
      d.v0 < data.knots_v[static_cast<size_t>(data.degree_v)] - tol ||
      d.v1 > data.knots_v[static_cast<size_t>(data.poles_v)] + tol)
    return nullptr;
  const bool rational = b->IsURational() || b->IsVRational();
  data.poles.resize(static_cast<Eigen::Index>(data.poles_u) * data.poles_v, 3);
  if (rational) data.weights.resize(data.poles.rows());
  for (int i = 1; i <= data.poles_u; ++i)
    for (int j = 1; j <= data.poles_v; ++j) {
      const Eigen::Index r = static_cast<Eigen::Index>(i - 1) * data.poles_v + (j - 1);
      const gp_Pnt& P = b->Pole(i, j);
      data.poles.row(r) << P.X(), P.Y(), P.Z();
      if (rational) data.weights[r] = b->Weight(i, j);
    }
  return std::make_shared<BSplineSurface>(name, std::move(data), d);
}

}  // namespace unfurl
