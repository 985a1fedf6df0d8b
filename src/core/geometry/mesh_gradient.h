#pragma once
/// Gradients of piecewise-linear scalar fields on triangle meshes, per triangle and per vertex
/// (Lawonn 2014, section 2.5.3).
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Gradient of the linear interpolant of phi (one value per vertex) on each triangle, #F x 3, in the
/// triangle's plane, units of phi per mm: eq. 15, grad = alpha x_f + beta y_f in the frame of eq. 9,
/// computed in the equivalent closed form sum_k phi_k (n_f x e_k) / (2 A_f) with e_k the edge
/// opposite corner k. Exact for the restriction of a linear function of space. The directional
/// derivative D_v phi is grad . v. Throws InvalidInput for a bad mesh (see mixed_voronoi_areas) or
/// phi with a size other than #V or non-finite values.
MatrixX3d face_gradients(const TriMesh& mesh, const Eigen::VectorXd& phi);

/// Gradient per vertex, #V x 3: the face gradients turned into each vertex's tangent plane (the
/// rotation of eq. 11 from the face normal to the vertex normal of vertex_normals.h) and averaged
/// with the corners' mixed Voronoi areas as weights, as section 2.5.3 prescribes. A vertex in no face
/// gets 0. Throws as face_gradients.
MatrixX3d vertex_gradients(const TriMesh& mesh, const Eigen::VectorXd& phi);

}  // namespace unfurl
