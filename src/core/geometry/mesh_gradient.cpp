#include "core/geometry/mesh_gradient.h"

#include <Eigen/Geometry>

#include "core/geometry/frame_rotation.h"
#include "core/geometry/mesh_checks.h"
#include "core/geometry/vertex_normals.h"
#include "core/geometry/voronoi_area.h"

namespace unfurl {
namespace {

MatrixX3d face_gradients_unchecked(const TriMesh& mesh, const Eigen::VectorXd& phi, MatrixX3d* face_normals) {
  MatrixX3d G(mesh.num_faces(), 3);
  if (face_normals) face_normals->resize(mesh.num_faces(), 3);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh.V.row(mesh.F(f, k));
    const Eigen::Vector3d c = (p[1] - p[0]).cross(p[2] - p[0]);  // 2 A n
    const double twice_area = c.norm();
    const Eigen::Vector3d n = c / twice_area;
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) g += phi[mesh.F(f, k)] * n.cross(p[(k + 2) % 3] - p[(k + 1) % 3]);
    G.row(f) = g.transpose() / twice_area;
    if (face_normals) face_normals->row(f) = n.transpose();
  }
  return G;
}

}  // namespace

MatrixX3d face_gradients(const TriMesh& mesh, const Eigen::VectorXd& phi) {
  geometry_detail::check_triangle_mesh(mesh, "face_gradients");
  geometry_detail::check_vertex_field(mesh, phi, "face_gradients");
  return face_gradients_unchecked(mesh, phi, nullptr);
}

MatrixX3d vertex_gradients(const TriMesh& mesh, const Eigen::VectorXd& phi) {
  geometry_detail::check_triangle_mesh(mesh, "vertex_gradients");
  geometry_detail::check_vertex_field(mesh, phi, "vertex_gradients");
  MatrixX3d face_n;
  const MatrixX3d G = face_gradients_unchecked(mesh, phi, &face_n);
  const MatrixX3d N = vertex_normals(mesh);
  const MatrixX3d corner_area = mixed_voronoi_areas(mesh).corner;
  MatrixX3d out = MatrixX3d::Zero(mesh.num_vertices(), 3);
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = mesh.F(f, k);
      const Eigen::Vector3d g = geometry_detail::rotate_between_normals(face_n.row(f), N.row(i), G.row(f));
      out.row(i) += corner_area(f, k) * g.transpose();
      weight[i] += corner_area(f, k);
    }
  }
  for (int i = 0; i < out.rows(); ++i)
    if (weight[i] > 0) out.row(i) /= weight[i];
  return out;
}

}  // namespace unfurl
