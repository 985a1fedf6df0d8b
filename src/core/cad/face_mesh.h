#pragma once
/// A CAD face as a triangle mesh: the triangles of the quads of its grid that reach inside its trim
/// (face_grid.h), grid points welded, and on a trimmed face those triangles clipped to the trim
/// (clip_to_trim.h), the cut points lifted onto the surface, so that the mesh's boundary lies on the
/// face's edges (Bennis et al. 1991, section 2.1: the grid's triangles are the surface's facets).
/// The mesh a join of faces welds (join_faces.h).
#include "core/cad/cad_model.h"
#include "core/cad/face_grid.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The mesh of the free quads of `fg` (every quad with a corner inside the trim): grid points welded
/// (grid_weld_map) and compacted, (u,v) as per-vertex texture coordinates (UV, FUV = F), mm.
TriMesh free_quad_mesh(const FaceGrid& fg);

/// The mesh of `face` sampled as `fg`: free_quad_mesh, and where the face is trimmed its triangles
/// clipped to the trim in (u,v) (clip_chart_to_trim), each cut point moved from its triangle's facet
/// onto the surface at its (u,v) (kept on the facet where that (u,v) is not the cut's own: a triangle
/// across the seam of a periodic face); vertices within 1e-6 of a grid step of each other (a grid
/// point on the trim cut at its own place, or from two sides) made one, the triangles that leaves
/// degenerate dropped. UV: (u,v) per vertex, FUV = F.
TriMesh face_mesh(const CadFace& face, const FaceGrid& fg);

}  // namespace unfurl
