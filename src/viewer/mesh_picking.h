#pragma once
/// Picking on a triangle mesh (the mesh form of picking.h, for the initial curves of the first seed on
/// meshes, docs/bennis_on_meshes.md): the triangle a camera ray hits first, the corner nearest to the
/// hit (the vertex a vertex-path curve goes through), and the segments that draw a vertex path or
/// mark a vertex on the surface. Pure geometry, no GL; rays are GLM, mesh rows enter through
/// render/glm_eigen.h.
#include <optional>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "picking.h"
#include "render/line_buffers.h"

namespace unfurl::viewer {

/// Where a ray meets a mesh: the distance along the ray, the face and the barycentric weights of its
/// three corners (F(face, 0..2)), summing to 1.
struct MeshHit {
  double t = 0;
  int face = -1;
  std::array<double, 3> weight{};
};

/// The nearest hit of `ray` on the triangles of `mesh` (either side counts, intersect_triangle);
/// nullopt when it misses.
std::optional<MeshHit> pick_mesh(const TriMesh& mesh, const Ray& ray);

/// The corner of the hit face nearest to the hit point (largest barycentric weight), as a vertex row.
int nearest_corner(const TriMesh& mesh, const MeshHit& hit);

/// The polyline through the vertices `path` of `mesh` as segments (mm), zero-length ones left out.
/// Throws InvalidInput for a vertex outside the mesh.
std::vector<render::Segment3> path_segments(const TriMesh& mesh, const std::vector<int>& path);

/// A small three-armed cross centred on vertex v (arms of length `size` mm along x, y and z), the
/// marker of a single picked vertex. Throws InvalidInput for a vertex outside the mesh.
std::vector<render::Segment3> vertex_marker(const TriMesh& mesh, int v, double size);

}  // namespace unfurl::viewer
