#pragma once
/// A flattened mesh as the scene draws it: GPU buffers plus a shift of their UVs and an optional piece
/// id. The viewer holds one MeshBuffers per piece (issue 5): re-flattening piece k uploads only k's
/// buffers, and a piece the layout merely moved keeps its buffers and gets a new uv_offset.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "render/mesh_buffers.h"

namespace unfurl::render {

struct PlacedMesh {
  const MeshBuffers* mesh = nullptr;
  /// Added to every UV in the shader, before texturing and in the pattern layout (mm for flat UVs).
  Eigen::Vector2d uv_offset = Eigen::Vector2d::Zero();
  int piece = -1;  ///< >= 0: the piece id of all its triangles (tint); -1: the buffers' own ids
};

/// Bounds of the 3D positions of all `meshes` (empty box for none).
Eigen::AlignedBox3d bounds(const std::vector<PlacedMesh>& meshes);

/// Bounds of the UVs of all `meshes`, each moved by its uv_offset (empty box for none).
Eigen::AlignedBox2d uv_bounds(const std::vector<PlacedMesh>& meshes);

/// Finite range of the per-vertex (vertex = true) or per-face scalar field over all `meshes` that
/// have it; nullopt when none has a finite value.
std::optional<ScalarRange> scalar_range(const std::vector<PlacedMesh>& meshes, bool vertex);

}  // namespace unfurl::render
