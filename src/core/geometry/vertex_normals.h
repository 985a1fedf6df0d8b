#pragma once
/// Unit vertex normals of a triangle mesh, the normals n_i that the shape-operator estimate of
/// Algorithm 1 differentiates (002_4737586061e84f8e.txt, section 2.5).
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Unit vertex normals (#V x 3) with Max's (1999) weights: each incident face adds
/// (e1 x e2) / (|e1|^2 |e2|^2) for its two edges e1, e2 from the vertex, which is exact for vertices
/// sampled on a sphere. Oriented like the faces (counter-clockwise faces seen from outside give
/// outward normals). A vertex in no face gets (0, 0, 0). Throws InvalidInput for an empty mesh,
/// non-finite coordinates, an index out of range or a degenerate triangle.
MatrixX3d vertex_normals(const TriMesh& mesh);

}  // namespace unfurl
