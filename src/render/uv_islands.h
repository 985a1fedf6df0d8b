#pragma once
/// UV islands: the connected pieces of a mesh's UV layout, used as default piece ids.
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl::render {

/// Piece id per face (#F): faces that share a UV index (FUV) belong to the same island; ids are
/// 0..k-1 in order of each island's first face. Without UVs every face is in piece 0.
/// Throws InvalidInput if FUV indexes outside UV.
Eigen::VectorXi uv_islands(const TriMesh& mesh);

}  // namespace unfurl::render
