#include "core/geometry/mesh_curvature.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/geometry/mesh_checks.h"
#include "core/geometry/vertex_normals.h"
#include "core/geometry/voronoi_area.h"

namespace unfurl {

MeshCurvatureResult mesh_curvature(const TriMesh& mesh) {
  geometry_detail::check_triangle_mesh(mesh, "mesh_curvature");
  const int nv = mesh.num_vertices();
  MeshCurvatureResult r;
  r.area = mixed_voronoi_areas(mesh).vertex;
  r.normal = vertex_normals(mesh);
  r.boundary = geometry_detail::boundary_vertex_mask(mesh);
  Eigen::VectorXd angle_sum = Eigen::VectorXd::Zero(nv);
  MatrixX3d lap = MatrixX3d::Zero(nv, 3);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh.V.row(mesh.F(f, k));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double s = a.cross(b).norm(), c = a.dot(b);
      angle_sum[mesh.F(f, k)] += std::atan2(s, c);
      const int i = mesh.F(f, (k + 1) % 3), j = mesh.F(f, (k + 2) % 3);
      const Eigen::RowVector3d d = (p[(k + 2) % 3] - p[(k + 1) % 3]).transpose() * (c / s);
      lap.row(i) += d;
      lap.row(j) -= d;
    }
  }
  r.angle_defect.resize(nv);
  r.K.resize(nv);
  r.H.resize(nv);
  for (int i = 0; i < nv; ++i) {
    const double full = r.boundary[static_cast<size_t>(i)] ? std::numbers::pi : 2 * std::numbers::pi;
    r.angle_defect[i] = full - angle_sum[i];
    const double A = r.area[i];
    r.K[i] = A > 0 ? r.angle_defect[i] / A : 0.0;
    const Eigen::RowVector3d dx = A > 0 ? Eigen::RowVector3d(lap.row(i) / (2 * A)) : Eigen::RowVector3d::Zero();
    const double sign = dx.dot(r.normal.row(i)) < 0 ? -1.0 : 1.0;
    r.H[i] = sign * dx.norm() / 2;
  }
  return r;
}

}  // namespace unfurl
