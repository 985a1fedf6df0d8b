#pragma once
/// Meshes for the curve tests, built in code: spheres tessellated two ways, a jittered plane, and noise.
#include <Eigen/Core>

#include "core/curves/surface_curve.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl::test {

/// The icosahedron subdivided `levels` times, vertices pushed onto the sphere of radius R about 0
/// (20 * 4^levels faces, outward): icosphere_mesh (core/mesh/sphere_mesh.h).
TriMesh icosphere(int levels, double R);

/// Latitude-longitude sphere of radius R: `rings` rings between the poles, `sectors` around (outward):
/// uv_sphere_mesh (core/mesh/sphere_mesh.h).
TriMesh uv_sphere(int rings, int sectors, double R);

/// The square [0, size]^2 at z = 0 as an n x n grid of quads, each split along a diagonal chosen by a
/// seeded coin, interior vertices moved by up to `jitter` of the spacing in x and y.
TriMesh jittered_plane(int n, double size, double jitter, unsigned seed);

/// mesh with every vertex moved by up to `normal` (along its normal) and `tangent` (in its tangent
/// plane) times the mean edge length, seeded.
TriMesh noisy(const TriMesh& mesh, double normal, double tangent, unsigned seed);

/// The 3D points (#P x 3) of the curve.
MatrixX3d curve_points(const TriMesh& mesh, const SurfaceCurve& c);

/// Distance from x to the polyline P (closed joins the ends), by brute force.
double distance_to_polyline(const Eigen::Vector3d& x, const MatrixX3d& P, bool closed);

/// Symmetric Hausdorff distance between two polylines, both sampled every `step` mm along their segments.
double hausdorff(const MatrixX3d& P, bool p_closed, const MatrixX3d& Q, bool q_closed, double step);

}  // namespace unfurl::test
