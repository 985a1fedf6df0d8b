#pragma once
/// A B-spline face of Open CASCADE (Geom_BSplineSurface, polynomial or rational, possibly inside a
/// rectangular trim) as the project's own BSplineSurface (core/surface/bspline_surface.h): its
/// degrees, knots, poles and weights copied once, then evaluated with derivatives by the basis
/// functions' derivatives (Piegl and Tiller 1997, A2.3 and A4.4), several times faster than a call
/// to Open CASCADE's D2 per point (bench/README.md, "CAD faces").
#include <Geom_Surface.hxx>
#include <Standard_Handle.hxx>
#include <string>

#include "core/surface/parametric_surface.h"

namespace unfurl {

/// The B-spline of `s` on `domain`, or null when `s` is no B-spline or `domain` leaves its knot range
/// once a periodic B-spline is unrolled (Open CASCADE then evaluates it: OcctSurface).
SurfacePtr bspline_from_occt(const std::string& name, const opencascade::handle<Geom_Surface>& s, const ParamDomain& domain);

}  // namespace unfurl
