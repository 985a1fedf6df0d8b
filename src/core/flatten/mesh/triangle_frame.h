#pragma once
/// A triangle of a mesh in an orthonormal frame of its own plane, as the mesh methods (lscm.h,
/// arap.h) need it: corner 0 at the origin, corner 1 on the positive x axis, corner 2 above it
/// (counter-clockwise, so the frame keeps the face's orientation).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The three corners of face f in its plane (mm). A face without a plane (a repeated corner, or
/// collinear corners) is laid on the line of its longest side, each corner's distance along it kept
/// (so every side keeps its length); all three at the origin when its corners coincide.
std::array<Eigen::Vector2d, 3> triangle_local_frame(const TriMesh& mesh, int f);

/// The area of every face (mm^2); F must index V.
std::vector<double> triangle_areas(const TriMesh& mesh);

/// Faces the mesh methods use: area above 1e-12 of the mean area (and finite).
std::vector<bool> faces_with_area(const std::vector<double>& areas);

}  // namespace unfurl
