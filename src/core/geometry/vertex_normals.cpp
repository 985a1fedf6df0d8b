#include "core/geometry/vertex_normals.h"

#include <Eigen/Geometry>

#include "core/geometry/mesh_checks.h"

namespace unfurl {

MatrixX3d vertex_normals(const TriMesh& mesh) {
  geometry_detail::check_triangle_mesh(mesh, "vertex_normals");
  MatrixX3d N = MatrixX3d::Zero(mesh.num_vertices(), 3);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F(f, k);
      const Eigen::Vector3d p = mesh.V.row(i);
      const Eigen::Vector3d e1 = mesh.V.row(mesh.F(f, (k + 1) % 3)).transpose() - p;
      const Eigen::Vector3d e2 = mesh.V.row(mesh.F(f, (k + 2) % 3)).transpose() - p;
      N.row(i) += e1.cross(e2).transpose() / (e1.squaredNorm() * e2.squaredNorm());
    }
  }
  for (int i = 0; i < N.rows(); ++i) {
    const double len = N.row(i).norm();
    if (len > 0) N.row(i) /= len;
  }
  return N;
}

}  // namespace unfurl
