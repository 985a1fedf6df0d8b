#pragma once
/// The growth loop of the first seed on a triangle mesh (Bennis et al. 1991, sections 2.1 and 3, in
/// mesh form; the design and its choices in docs/bennis_on_meshes.md):
///
/// 1. The initial curve, a vertex path C = (c_0 .. c_n), is developed keeping its geodesic curvature
///    and chord lengths (the angle preserver of section 3.3 along it, as develop_curve_geodesic does on
///    a grid): P(c_0) = (0, 0), the first chord along +y.
/// 2. Rings play the parallel curves and parent chains the transversals (mesh_parallels.h): by default
///    the bands of the geodesic distance d from C by fast marching (or the heat method) and its
///    steepest descent along the edges; or (ParallelsRule::Hops) the hop distance h(v), edges from C over the free
///    faces, with the layered distance d(v) = min over neighbours u one hop nearer of d(u) + |uv|. Ring k holds the
///    faces whose farthest vertex is in band k; within a ring, faces are taken in the order of d.
/// 3. A vertex v is placed by the angle preserver along its transversal: from its parent p and p's
///    parent (the geodesic curvature of the transversal kept), or, where p is on C, from p and p's
///    neighbour on C (the cross angle with the initial curve, section 3.4). Where that chain is not in
///    the piece, or its placement would fold the face, v is placed by unfolding the face across its
///    glued edge (both new edge lengths kept).
/// 4. A face joins the piece only if the piece stays a topological disc (it is glued to the piece's
///    boundary along one edge with a new third vertex, or along two consecutive edges), keeps its
///    orientation (no flip), meets no face already placed but at shared corners (exactly:
///    geometry/flat_triangles_meet.h, on a hashed grid), stretches no edge by more than half, and
///    keeps its isometric distortion max(d_p, 1/d_q) (Azariadis and Sapidis 2005, eqs. 33-34) within
///    GrowOptions::max_face_isometric (kMaxFaceIsometric by default; `--max-face-distortion`). Faces
///    refused stay free for another piece; so a band around a closed curve or a cylinder stops before
///    it closes on itself.
/// 5. The piece grows ring by ring on the left of C (the side of the faces that hold c_k -> c_k+1),
///    then on the right, until the ring's Cr (eq. 1 in ring form: the mean relative error of the flat
///    length of the ring's edges joining two of its vertices, in band k at both ends) passes that side's
///    threshold: that ring is taken back and the side ends. If neither first ring passes, each is grown
///    again by unfolding alone, refusing a face that closes a fan with its new edge off by more than the
///    threshold, and a face unfolded across such a closing edge whose new edge to its far end is off by
///    more: every edge of such a ring is exact or within the threshold, so it meets the threshold, and
///    its side grows on as usual. Only where that adds nothing either (every face refused) is the
///    better first ring kept above the threshold (over_threshold), as on grids.
///
/// On a triangulated grid with C a grid curve, the bands (and the hops) are the grid rows, the parents the grid
/// neighbours of the previous row and the ring's edges the curve's chords: the steps of
/// develop_geodesic (grid/geodesic.h), with the mesh's vertex normals for the surface's.
#include <vector>

#include "core/flatten/grid/grid_piece.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/flatten/mesh/mesh_parallels.h"
#include "core/flatten/mesh/mesh_piece.h"

namespace unfurl {

/// The default of GrowOptions::max_face_isometric: the most isometric distortion max(d_p, 1/d_q) a
/// face may take in a growing piece; a face placed beyond it by the angle preserver is unfolded
/// instead, and one beyond it either way is refused. The edge bound (no edge off by more than half)
/// alone lets a sliver shear or collapse without limit: libcgal-demo's mpi.off kept a face of 1.3e6
/// under geodesic, man.off one of 834, cow.off 167. (4 and 20 gave similar piece counts on cow, man
/// and lion-head, 4 the lowest distortion.)
inline constexpr double kMaxFaceIsometric = GrowOptions{}.max_face_isometric;

/// Grows one piece around the vertex path `curve` (consecutive vertices neighbours; closed when its
/// last vertex is its first) over the faces with free_face[f] != 0, with the thresholds of `opts` and
/// the parallels `parallels` makes (it keeps the heat method's factorisation for the next curves on
/// the same mesh). The piece is empty when no free face touches the curve. Throws InvalidInput for a
/// vertex outside the mesh, consecutive vertices that are not neighbours, a path shorter than two
/// vertices, negative or NaN thresholds, or a max_face_isometric under 1 or NaN.
MeshPiece grow_mesh_piece(const MeshGraph& g, const std::vector<int>& curve,
                          const std::vector<unsigned char>& free_face, const GrowOptions& opts,
                          const ParallelsMaker& parallels);

/// grow_mesh_piece above with the parallels of `rule` (for heat, the heat method factored for this one call).
MeshPiece grow_mesh_piece(const MeshGraph& g, const std::vector<int>& curve,
                          const std::vector<unsigned char>& free_face, const GrowOptions& opts = {},
                          ParallelsRule rule = ParallelsRule::Marching);

}  // namespace unfurl
