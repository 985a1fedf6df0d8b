#pragma once
/// The glTF vertices of a triangle mesh with per-corner UVs: glTF has one index per corner for all
/// attributes, so a vertex seen with two UV rows becomes two glTF vertices (Khronos glTF 2.0
/// specification, section 3.7.2.1 "Overview" of meshes: attributes share the indices). Shared by the
/// writers gltf_write.cpp and gltf_flattening.cpp.
#include <cstdint>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl::detail {

/// The distinct (vertex, UV row) pairs of a mesh's corners, numbered by first occurrence in corner
/// order (corner 3 f + k is F(f, k) with FUV(f, k)).
struct GltfCorners {
  std::vector<int> vertex;             ///< per glTF vertex: its row of V
  std::vector<int> uv;                 ///< per glTF vertex: its row of UV
  std::vector<std::uint32_t> indices;  ///< 3 #F: the glTF vertex of each corner
};

/// GltfCorners of the faces F with UV indices FUV (both #F x 3, FUV(f, k) in [0, num_uv)).
GltfCorners gltf_corners(const MatrixX3i& F, const MatrixX3i& FUV, int num_uv);

}  // namespace unfurl::detail
