#pragma once
/// The adjacency a piece grows over on a triangle mesh (the first seed on meshes, docs/bennis_on_meshes.md):
/// each vertex's neighbours with the edge lengths and the faces on either side of each directed edge,
/// each face's neighbour across each of its sides, face areas and unit vertex normals.
#include <Eigen/Core>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct MeshGraph {
  const TriMesh* mesh = nullptr;  ///< not owned; must outlive the graph
  std::vector<int> start;         ///< #V + 1 offsets into nbr (CSR)
  std::vector<int> nbr;           ///< neighbours of each vertex, ascending
  std::vector<double> len;        ///< 3D length of each entry's edge, mm
  std::vector<int> face_of;       ///< the face holding the directed side v -> nbr (-1: none)
  std::vector<int> twin;          ///< the entry of the same edge from its other end
  MatrixX3i across;               ///< #F x 3: face across side k (F(f,k) -> F(f,(k+1)%3)), -1 if none
  std::vector<double> area;       ///< #F surface areas, mm^2
  MatrixX3d N;                    ///< #V x 3 unit vertex normals, oriented like the faces
  double mean_edge = 0;           ///< mean edge length, mm

  /// The entry of edge u -> w in nbr (-1 when u and w are not neighbours).
  int entry(int u, int w) const;
  /// The face holding the directed side u -> w (-1 when none).
  int face(int u, int w) const {
    const int e = entry(u, w);
    return e < 0 ? -1 : face_of[static_cast<size_t>(e)];
  }
};

/// The graph of `mesh` (kept by pointer). On a non-manifold edge the first face of each direction is
/// kept. Normals: Max's weighting (vertex_normals.h), area weighting where the mesh has degenerate
/// triangles. Throws InvalidInput for an index out of range or non-finite coordinates.
MeshGraph mesh_graph(const TriMesh& mesh);

}  // namespace unfurl
