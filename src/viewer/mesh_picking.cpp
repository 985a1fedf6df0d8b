#include "mesh_picking.h"

#include <string>

#include "core/error.h"
#include "render/glm_eigen.h"

namespace unfurl::viewer {

namespace {

void check_vertex(const TriMesh& mesh, int v) {
  if (v < 0 || v >= mesh.num_vertices())
    throw InvalidInput(error_message("vertex " + std::to_string(v),
                                     "outside the mesh of " + std::to_string(mesh.num_vertices()) + " vertices"));
}

}  // namespace

std::optional<MeshHit> pick_mesh(const TriMesh& mesh, const Ray& ray) {
  std::optional<MeshHit> best;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const auto r = intersect_triangle(ray, render::to_glm(a), render::to_glm(b), render::to_glm(c));
    if (!r || (best && (*r)[0] >= best->t)) continue;
    best = MeshHit{(*r)[0], f, {1.0 - (*r)[1] - (*r)[2], (*r)[1], (*r)[2]}};
  }
  return best;
}

int nearest_corner(const TriMesh& mesh, const MeshHit& hit) {
  int k = 0;
  for (int j = 1; j < 3; ++j)
    if (hit.weight[static_cast<size_t>(j)] > hit.weight[static_cast<size_t>(k)]) k = j;
  return mesh.F(hit.face, k);
}

std::vector<render::Segment3> path_segments(const TriMesh& mesh, const std::vector<int>& path) {
  for (int v : path) check_vertex(mesh, v);
  std::vector<render::Segment3> out;
  for (size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector3d a = mesh.V.row(path[k - 1]), b = mesh.V.row(path[k]);
    if (a != b) out.push_back({a, b});
  }
  return out;
}

std::vector<render::Segment3> vertex_marker(const TriMesh& mesh, int v, double size) {
  check_vertex(mesh, v);
  const Eigen::Vector3d p = mesh.V.row(v);
  std::vector<render::Segment3> out;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d = 0.5 * size * Eigen::Vector3d::Unit(k);
    out.push_back({p - d, p + d});
  }
  return out;
}

}  // namespace unfurl::viewer
