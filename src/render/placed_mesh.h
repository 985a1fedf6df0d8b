#pragma once
/// A flattened mesh as the scene draws it: GPU buffers plus a placement of their UVs (a rotation, then
/// a shift: a chart's ChartPlacement) and an optional piece id. The viewer holds one MeshBuffers per
/// piece (issue 5): re-flattening piece k uploads only k's buffers, and a piece the layout merely
/// moved or turned keeps its buffers and gets a new uv_offset and uv_rotation.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "render/mesh_buffers.h"

namespace unfurl::render {

struct PlacedMesh {
  const MeshBuffers* mesh = nullptr;
  /// Added to every (rotated) UV in the shader, before texturing and in the pattern layout (mm for
  /// flat UVs).
  Eigen::Vector2d uv_offset = Eigen::Vector2d::Zero();
  int piece = -1;  ///< >= 0: the piece id of all its triangles (tint); -1: the buffers' own ids
  /// Radians counter-clockwise: every UV is turned by R(uv_rotation) about the origin of its own frame
  /// before uv_offset is added (ChartPlacement's p_layout = R p + translation).
  double uv_rotation = 0;
  /// Reflect every UV's u (u -> -u) before the rotation (ChartPlacement::mirror).
  bool uv_mirror = false;
};

/// R(angle) = [cos -sin; sin cos], the rotation of ChartPlacement::apply, as the shader applies it.
Eigen::Matrix2d uv_rotation_matrix(double angle);
/// The linear part of a mesh's UV placement as the shader applies it: R(uv_rotation) diag(-1, 1) when
/// uv_mirror, else R(uv_rotation) (ChartPlacement::linear).
Eigen::Matrix2d uv_placement_matrix(const PlacedMesh& m);

/// Bounds of the 3D positions of all `meshes` (empty box for none).
Eigen::AlignedBox3d bounds(const std::vector<PlacedMesh>& meshes);

/// Bounds of the UVs of all `meshes`, each placed by its uv_mirror, uv_rotation and uv_offset (empty box for
/// none): the box of each mesh's UV box turned and moved, which is the bounds of its placed UVs when
/// the rotation is a multiple of pi/2 and contains them otherwise.
Eigen::AlignedBox2d uv_bounds(const std::vector<PlacedMesh>& meshes);

/// Finite range of the per-vertex (vertex = true) or per-face scalar field over all `meshes` that
/// have it; nullopt when none has a finite value.
std::optional<ScalarRange> scalar_range(const std::vector<PlacedMesh>& meshes, bool vertex);

}  // namespace unfurl::render
