#pragma once
/// Triangle meshes of the sphere of radius R about the origin, built in code (benchmarks, tests,
/// examples): the subdivided icosahedron, with nearly uniform triangles, and the latitude-longitude
/// sphere, with rings of quads split into triangles and fans at the poles. Both are closed, oriented
/// outward (counter-clockwise seen from outside), every vertex exactly on the sphere up to rounding.
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The regular icosahedron inscribed in the sphere of radius R, each triangle split into four
/// `levels` times at its edge midpoints, which are pushed onto the sphere: 10 * 4^levels + 2
/// vertices, 20 * 4^levels faces. levels >= 0.
TriMesh icosphere_mesh(int levels, double R);

/// The latitude-longitude sphere of radius R: the poles (0, 0, +-R) as vertices 0 and #V - 1, and
/// rings - 1 rings of `sectors` vertices at polar angles pi i / rings (i = 1 .. rings - 1) and
/// azimuths 2 pi j / sectors, vertex 1 + (i - 1) sectors + j; a fan of `sectors` triangles at each
/// pole and two triangles per quad between rings: 2 sectors (rings - 1) faces. rings >= 2, sectors >= 3.
TriMesh uv_sphere_mesh(int rings, int sectors, double R);

}  // namespace unfurl
