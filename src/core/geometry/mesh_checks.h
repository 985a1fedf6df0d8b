#pragma once
/// Input checks shared by the discrete differential geometry of geometry/ (internal to the folder):
/// every public function validates its mesh and fields here, so bad input throws one InvalidInput.
#include <Eigen/Core>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl::geometry_detail {

/// Throws InvalidInput(error_message(where, ...)) unless mesh has vertices and faces, finite
/// coordinates, face indices in range, and every triangle non-degenerate (twice its area above 1e-12
/// of its longest edge squared, so no repeated index and no collinear corners).
void check_triangle_mesh(const TriMesh& mesh, const char* where);

/// Throws InvalidInput unless phi has one finite value per vertex of mesh.
void check_vertex_field(const TriMesh& mesh, const Eigen::VectorXd& phi, const char* where);

/// True for vertices on an edge with exactly one face (or on a non-manifold edge), #V.
std::vector<bool> boundary_vertex_mask(const TriMesh& mesh);

}  // namespace unfurl::geometry_detail
