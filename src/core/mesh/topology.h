#pragma once
/// Combinatorial structure of a TriMesh: unique edges and the faces around them, boundary loops,
/// connected components, Euler characteristic and UV seams. Everything is built from F by sorting
/// (counting sort on the smaller endpoint), in contiguous arrays: O(#F) time, no per-edge maps.
#include <Eigen/Core>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

using MatrixX2i = Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// Unique undirected edges of a triangle mesh and the face corners ("half-edges") on each edge.
/// A half-edge is the directed side of face f from corner k to corner (k+1)%3, numbered h = 3*f + k;
/// its face is h / 3 and its corner h % 3. Sides whose two corners carry the same vertex (faces with a
/// repeated index) are not edges: they get FE = -1 and appear in no edge.
struct EdgeTopology {
  MatrixX2i E;                      ///< #E x 2 vertex pairs, E(e,0) < E(e,1), rows in lexicographic order
  MatrixX3i FE;                     ///< #F x 3, FE(f,k) = edge joining F(f,k) and F(f,(k+1)%3), or -1 (see above)
  std::vector<int> edge_start;      ///< #E+1 offsets into edge_halfedges (CSR layout)
  std::vector<int> edge_halfedges;  ///< half-edges h = 3f+k of edge e, ascending, in [edge_start[e], edge_start[e+1])

  /// Number of unique edges #E.
  int num_edges() const { return static_cast<int>(E.rows()); }
  /// Number of face sides on edge e: 1 on the boundary, 2 inside a manifold, more on non-manifold edges.
  int valence(int e) const { return edge_start[e + 1] - edge_start[e]; }
  /// The row of the edge joining vertices a and b (either order), by binary search over the sorted
  /// rows of E; -1 when they are not joined.
  int find_edge(int a, int b) const;
};

/// Builds the unique edges of mesh.F and their half-edges (see EdgeTopology) in O(#F); 1M faces take
/// a few tens of milliseconds. Throws InvalidInput if a face index is out of range.
EdgeTopology edge_topology(const TriMesh& mesh);

/// Boundary loops: the edges with exactly one face, chained into ordered vertex loops. Each loop
/// starts along the direction of its first edge's face, so for counter-clockwise faces the surface lies
/// to the left (the outer loop of a disc runs counter-clockwise seen from the front). Loops are
/// simple: at a pinched boundary vertex (two boundary arcs meeting, e.g. two triangles sharing only a
/// vertex) the boundary is split into separate loops. On non-manifold input, where a vertex meets an
/// odd number of boundary edges, a chain that cannot close is followed both ways as far as it goes and
/// returned as a loop whose last vertex is not joined to its first (three triangles on one edge a-b
/// give a closed loop of 4 and an open arc of 3). Order and start vertices are deterministic: walks start at the
/// unused boundary edge of smallest id, at the tail of its half-edge. Throws InvalidInput if a face
/// index is out of range.
std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh);
/// Same as boundary_loops(mesh) with a precomputed edge_topology(mesh).
std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh, const EdgeTopology& topo);

/// What joins two faces into one component.
enum class FaceConnectivity {
  shared_edge,    ///< faces are neighbours when they share an edge (two fans pinched at a vertex: 2 components)
  shared_vertex,  ///< faces are neighbours when they share a vertex (two pinched fans: 1 component)
};

/// Tunables of connected_components.
struct ComponentsOptions {
  FaceConnectivity connectivity = FaceConnectivity::shared_edge;  ///< what joins faces
};

/// Face components of a mesh.
struct ComponentsResult {
  Eigen::VectorXi face_component;  ///< #F component id per face, in 0..count-1, numbered by first face
  int count = 0;                   ///< number of components (vertices in no face belong to none)
};

/// Connected components of the faces (union-find, O(#F)). Isolated vertices are not components.
/// Throws InvalidInput if a face index is out of range.
ComponentsResult connected_components(const TriMesh& mesh, const ComponentsOptions& opts = {});
/// Same with a precomputed edge_topology(mesh) (used for FaceConnectivity::shared_edge).
ComponentsResult connected_components(const TriMesh& mesh, const EdgeTopology& topo,
                                      const ComponentsOptions& opts = {});

/// Euler characteristic chi = #V - #E + #F, counting every row of V (an isolated vertex adds 1) and
/// the unique edges of edge_topology. Tetrahedron 2, disc 1, torus 0. Throws InvalidInput if a face
/// index is out of range.
int euler_characteristic(const TriMesh& mesh);

/// Edges of the UV layout's boundary: 3D edges whose faces do not all use the same pair of UV indices
/// (FUV) at its two endpoints (seams), plus the edges with a single face (mesh boundary). Without UVs
/// only the boundary edges are returned. Result #S x 2 vertex pairs (a < b) in lexicographic order.
/// Throws InvalidInput if an index in F or FUV is out of range.
MatrixX2i seam_edges(const TriMesh& mesh);
/// The same edges as seam_edges(mesh), as ascending ids into topo.E of edge_topology(mesh).
std::vector<int> seam_edge_ids(const TriMesh& mesh, const EdgeTopology& topo);

}  // namespace unfurl
