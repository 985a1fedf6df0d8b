#include "core/geometry/mesh_divergence.h"

#include <Eigen/Geometry>
#include <string>

#include "core/error.h"
#include "core/geometry/mesh_checks.h"

namespace unfurl {

Eigen::VectorXd vertex_divergence(const TriMesh& mesh, const MatrixX3d& X) {
  geometry_detail::check_triangle_mesh(mesh, "vertex_divergence");
  if (X.rows() != mesh.num_faces())
    throw InvalidInput(error_message("vertex_divergence", "the field has " + std::to_string(X.rows()) + " vectors for " +
                                                              std::to_string(mesh.num_faces()) + " faces"));
  if (!X.allFinite()) throw InvalidInput(error_message("vertex_divergence", "the field has non-finite values"));
  Eigen::VectorXd div = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh.V.row(mesh.F(f, k));
    const Eigen::Vector3d x = X.row(f);
    double cot[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      cot[k] = a.dot(b) / a.cross(b).norm();
    }
    for (int k = 0; k < 3; ++k) {
      const int j = (k + 1) % 3, l = (k + 2) % 3;
      // Edge k->j is opposite corner l, edge k->l opposite corner j.
      div[mesh.F(f, k)] += 0.5 * (cot[l] * (p[j] - p[k]).dot(x) + cot[j] * (p[l] - p[k]).dot(x));
    }
  }
  return div;
}

}  // namespace unfurl
