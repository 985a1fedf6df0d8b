#pragma once
/// Small meshes built in code for the renderer tests (no dependency on the core's surface code).
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"
#include "render/line_buffers.h"

namespace unfurl::render::test {

/// A width x height mm rectangle in the z = 0 plane with corner (x0, y0), nx x ny cells split into two
/// triangles each (counter-clockwise seen from +z), UV = (x, y) in mm: an exact flattening.
TriMesh make_plane(double width, double height, int nx, int ny, double x0 = 0.0, double y0 = 0.0);

/// Two planes side by side as one mesh with two UV islands: the left one [0, w] x [0, h] and the right
/// one [w, 2w] x [0, h] in 3D, each with its own UV indices; the right island is laid out shifted by
/// `gap` mm in u.
TriMesh make_two_pieces(double width, double height, int nx, int ny, double gap);

/// A UV sphere of `radius` mm centred at the origin (z up) with n_lon x n_lat quads (poles as
/// triangle fans). UV = (longitude / 2 pi, latitude / pi + 1/2): Catmull's parameter coordinates, with
/// a seam at longitude 0 where u = 0 and u = 1 meet.
TriMesh make_uv_sphere(double radius, int n_lon, int n_lat);

/// The seam of make_uv_sphere (the meridian at longitude 0), as segments.
std::vector<Segment3> uv_sphere_seam(double radius, int n_lat);

/// An open cylinder of radius r and height h around z covering angles [0, angle]: n_around x n_up
/// quads. `catmull` selects the UVs: true gives the parameters (theta / angle, z / h), false the
/// exact development (r theta, z) in mm.
TriMesh make_cylinder_patch(double radius, double height, double angle, int n_around, int n_up, bool catmull);

}  // namespace unfurl::render::test
