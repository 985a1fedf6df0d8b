#pragma once
/// Small meshes built in code, with known topology, for the mesh and IO tests.
#include "core/mesh/tri_mesh.h"

namespace unfurl::test {

/// Regular-ish tetrahedron, 4 vertices, 4 outward (counter-clockwise) faces: closed, genus 0, chi = 2.
TriMesh tetrahedron();

/// Unit square [0,1]^2 at z = 0: vertices (0,0),(1,0),(1,1),(0,1), faces (0,1,2),(0,2,3); UV = (x, y).
/// One boundary loop of 4 vertices, chi = 1.
TriMesh unit_square();

/// n x n grid of quads over [0,1]^2 at z = 0, each split into 2 triangles: (n+1)^2 vertices, 2 n^2
/// faces, a disc (chi = 1) with one boundary loop of 4n vertices; UV = (x, y), one UV per vertex.
TriMesh grid_disc(int n);

/// Closed torus from an n x m grid with both directions wrapped (radii 2 and 0.5): n*m vertices,
/// 2 n m faces, chi = 0, genus 1. Requires n, m >= 3.
TriMesh torus(int n, int m);

/// Unit cube, 8 vertices, 12 outward faces, with a cross-shaped UV unfolding (14 UVs): 7 of its 18
/// edges are UV seams.
TriMesh cube_with_seams();

/// Three triangles (0,1,2), (1,0,3), (0,1,4) sharing edge 0-1: one non-manifold edge.
TriMesh bowtie_edge();

/// Two fans of 3 triangles around vertex 0 that share only that vertex (vertex 0 is pinched):
/// 9 vertices, 6 faces; vertex 0 has two fans, the boundary splits into two loops of 5 vertices.
TriMesh pinched_fans();

/// A tetrahedron and a unit square offset by (3,0,0): two components, 8 vertices, 6 faces.
TriMesh two_components();

/// Moebius strip from a 6 x 1 quad strip with a half twist: non-orientable, one boundary loop.
TriMesh moebius_strip();

/// The octahedron subdivided `levels` times (each triangle into 4), every vertex on the unit sphere:
/// 4^(levels+1) + 2 vertices, 8 * 4^levels outward faces, closed, genus 0. The equator z = 0 runs along edges.
TriMesh icosphere(int levels);

/// A cone of half-angle `half_angle` (radians) around the z axis, apex at the origin, as a disc: the
/// apex (vertex 0), then `rings` rings of `segments` vertices out to slant length 1.
TriMesh cone_disc(double half_angle, int rings, int segments);

}  // namespace unfurl::test
