#pragma once
/// The discrete divergence of a tangent vector field given per triangle (Crane, Weischedel and
/// Wardetzky 2013, section 3.2, the integrated divergence of the heat method).
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The integrated divergence at each vertex i of the field X (#F x 3, one vector per triangle, mm^0 or
/// any unit): (div X)_i = 1/2 sum_{faces f at i} cot(theta_1) (e_1 . X_f) + cot(theta_2) (e_2 . X_f), e_1
/// and e_2 the edges of f leaving i and theta_1, theta_2 the angles of f opposite them (Crane et al.
/// 2013, section 3.2). The adjoint of face_gradients under the face-area inner product:
/// sum_i phi_i (div X)_i = -sum_f A_f grad(phi)_f . X_f for every phi, so (div grad phi) = L phi / 2 with
/// L the cotangent laplace_beltrami. #V values (0 at a vertex in no face). Throws InvalidInput for a bad
/// mesh (see mixed_voronoi_areas) or X not #F x 3 or not finite.
Eigen::VectorXd vertex_divergence(const TriMesh& mesh, const MatrixX3d& X);

}  // namespace unfurl
