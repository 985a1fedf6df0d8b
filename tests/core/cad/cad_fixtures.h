#pragma once
/// CAD models the tests build through Open CASCADE and write as STEP or IGES into their scratch
/// folder: a cylinder, a cone, a B-spline patch on a cylinder trimmed by a circle, a half cylinder
/// with its top.
#include <TopoDS_Shape.hxx>
#include <string>

namespace unfurl::test {

/// Writes `shape` as STEP (AP214) to `path`; fails the test when the writer refuses.
void write_step(const TopoDS_Shape& shape, const std::string& path);
/// Writes `shape` as IGES (faces as trimmed surfaces, millimetres) to `path`.
void write_iges(const TopoDS_Shape& shape, const std::string& path);

/// The solid cylinder of radius r and height h about z (lateral face, top and bottom discs).
TopoDS_Shape cylinder_solid(double r, double h);
/// The box [0, a] x [0, b] x [0, c]: six plane faces, three of them reversed against their planes.
TopoDS_Shape box_solid(double a, double b, double c);
/// The solid cone with base radius r at z = 0 and apex at z = h.
TopoDS_Shape cone_solid(double r, double h);
/// A B-spline surface approximating the cylinder x = R sin(s/R), y = t, z = R cos(s/R) over
/// s, t in [0, L] (GeomAPI_PointsToBSplineSurface through 21 x 21 points), as one face trimmed by the
/// circle of centre (0.5, 0.5) and radius rho in its (u,v) parameters.
TopoDS_Shape trimmed_bspline_patch(double R, double L, double rho);
/// Open CASCADE's exact rational B-spline (NURBS) of the cylinder of radius r, height h, over an
/// angle of `angle` radians, as one untrimmed face.
TopoDS_Shape nurbs_cylinder_face(double r, double h, double angle);
/// The disc of radius r in the plane z = 0 (a plane face trimmed by a circle; its (u,v) are x, y).
TopoDS_Shape plane_disc(double r);
/// The cylinder of radius R about z as one face trimmed by the ellipse of (u,v) = (angle, height)
/// centred at (pi, 2a) with semi-axes a / R along u and a along v: a curve that develops into the
/// circle of radius a (its developed area pi a^2).
TopoDS_Shape cylinder_face_trimmed_to_develop_a_circle(double R, double a);
/// Two faces of a half cylinder (radius r, height h, angle pi) sharing its top half circle: the
/// lateral face and the top half disc, as one shell.
TopoDS_Shape half_cylinder_with_top(double r, double h);

/// The lateral face of the cylinder of radius r and height h about z split into two half faces
/// (angles 0 to pi and pi to 2 pi) sewn into one shell: they share the two lines x = +-r, y = 0.
TopoDS_Shape split_cylinder(double r, double h);

}  // namespace unfurl::test
