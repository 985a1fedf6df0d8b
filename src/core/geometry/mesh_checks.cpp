#include "core/geometry/mesh_checks.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/mesh/topology.h"

namespace unfurl::geometry_detail {

void check_triangle_mesh(const TriMesh& mesh, const char* where) {
  const int nv = mesh.num_vertices();
  if (nv == 0 || mesh.num_faces() == 0) throw InvalidInput(error_message(where, "mesh has no vertices or no faces"));
  if (!mesh.V.allFinite()) throw InvalidInput(error_message(where, "vertex coordinates are not finite"));
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int i = mesh.F(f, c);
      if (i < 0 || i >= nv)
        throw InvalidInput(error_message(where, "face " + std::to_string(f) + " has vertex index " + std::to_string(i) +
                                                    " outside [0, " + std::to_string(nv) + ")"));
    }
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    const double twice_area = (b - a).cross(c - a).norm();
    if (!(twice_area > 1e-12 * longest))
      throw InvalidInput(error_message(where, "face " + std::to_string(f) + " is degenerate (zero area)"));
  }
}

void check_vertex_field(const TriMesh& mesh, const Eigen::VectorXd& phi, const char* where) {
  if (phi.size() != mesh.num_vertices())
    throw InvalidInput(error_message(where, "scalar field has " + std::to_string(phi.size()) + " values for " +
                                                std::to_string(mesh.num_vertices()) + " vertices"));
  if (!phi.allFinite()) throw InvalidInput(error_message(where, "scalar field is not finite"));
}

std::vector<bool> boundary_vertex_mask(const TriMesh& mesh) {
  const EdgeTopology topo = edge_topology(mesh);
  std::vector<bool> boundary(static_cast<size_t>(mesh.num_vertices()), false);
  for (int e = 0; e < topo.num_edges(); ++e) {
    if (topo.valence(e) != 2) {
      boundary[static_cast<size_t>(topo.E(e, 0))] = true;
      boundary[static_cast<size_t>(topo.E(e, 1))] = true;
    }
  }
  return boundary;
}

}  // namespace unfurl::geometry_detail
