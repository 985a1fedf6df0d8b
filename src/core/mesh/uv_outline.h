#pragma once
/// The outline of a mesh's UV layout: the sides of the flat pattern (chart boundaries and cuts), what
/// the renderer draws around a flattened piece.
#include "core/mesh/topology.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Edges of the UV layout used by exactly one face: undirected pairs of UV indices (FUV) taken from
/// the sides of the faces, a side whose two corners share a UV index being no edge. Result #B x 2 UV
/// index pairs (a < b) in lexicographic order; empty without UVs. A UV edge used by two faces is
/// inside a chart; by three or more, a non-manifold layout, and not on the outline either. Throws
/// InvalidInput if an index in FUV is outside UV.
MatrixX2i uv_outline(const TriMesh& mesh);

}  // namespace unfurl
