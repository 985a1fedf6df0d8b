#include "core/geometry/voronoi_area.h"

#include <Eigen/Geometry>

#include "core/geometry/mesh_checks.h"

namespace unfurl {

VoronoiAreas mixed_voronoi_areas(const TriMesh& mesh) {
  geometry_detail::check_triangle_mesh(mesh, "mixed_voronoi_areas");
  VoronoiAreas out;
  out.corner.resize(mesh.num_faces(), 3);
  out.vertex = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = mesh.V.row(mesh.F(f, k));
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    // Corner k: edges to the other corners; the dot product sign tells whether it is obtuse.
    double dot[3], cot[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      dot[k] = a.dot(b);
      cot[k] = dot[k] / (2 * area);  // |a x b| = 2 area
    }
    const int obtuse = dot[0] < 0 ? 0 : dot[1] < 0 ? 1 : dot[2] < 0 ? 2 : -1;
    for (int k = 0; k < 3; ++k) {
      double share;
      if (obtuse < 0) {
        const int q = (k + 1) % 3, r = (k + 2) % 3;
        share = ((p[r] - p[k]).squaredNorm() * cot[q] + (p[q] - p[k]).squaredNorm() * cot[r]) / 8;
      } else {
        share = obtuse == k ? area / 2 : area / 4;
      }
      out.corner(f, k) = share;
      out.vertex[mesh.F(f, k)] += share;
    }
  }
  return out;
}

}  // namespace unfurl
