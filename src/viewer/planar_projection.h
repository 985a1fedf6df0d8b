#pragma once
/// A stand-in for Catmull's parameter coordinates on a mesh read from a file, which has none.
#include "core/mesh/tri_mesh.h"

namespace unfurl::viewer {

/// Sets UVs by orthogonal projection onto the plane of the two longest axes of the bounding box (mm),
/// one UV per vertex (FUV = F).
void set_planar_projection_uv(TriMesh& mesh);

}  // namespace unfurl::viewer
