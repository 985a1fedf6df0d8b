#include "core/mesh/mesh_from_lists.h"

namespace unfurl {

TriMesh mesh_from_lists(const std::vector<Eigen::Vector3d>& V, const std::vector<Eigen::Vector3i>& F) {
  TriMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (size_t i = 0; i < V.size(); ++i) mesh.V.row(static_cast<Eigen::Index>(i)) = V[i].transpose();
  mesh.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t i = 0; i < F.size(); ++i) mesh.F.row(static_cast<Eigen::Index>(i)) = F[i].transpose();
  return mesh;
}

}  // namespace unfurl
