#include "render/placed_mesh.h"

#include <algorithm>
#include <cmath>

namespace unfurl::render {

Eigen::Matrix2d uv_rotation_matrix(double angle) {
  Eigen::Matrix2d R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R;
}

Eigen::Matrix2d uv_placement_matrix(const PlacedMesh& m) {
  Eigen::Matrix2d R = uv_rotation_matrix(m.uv_rotation);
  if (m.uv_mirror) R.col(0) = -R.col(0);
  return R;
}

Eigen::AlignedBox3d bounds(const std::vector<PlacedMesh>& meshes) {
  Eigen::AlignedBox3d b;
  b.setEmpty();
  for (const PlacedMesh& m : meshes)
    if (m.mesh) b.extend(m.mesh->bounds());
  return b;
}

Eigen::AlignedBox2d uv_bounds(const std::vector<PlacedMesh>& meshes) {
  Eigen::AlignedBox2d b;
  b.setEmpty();
  for (const PlacedMesh& m : meshes) {
    if (!m.mesh) continue;
    const Eigen::AlignedBox2d& u = m.mesh->uv_bounds();
    if (m.uv_rotation == 0 && !m.uv_mirror) {
      b.extend(u.min() + m.uv_offset);
      b.extend(u.max() + m.uv_offset);
      continue;
    }
    const Eigen::Matrix2d R = uv_placement_matrix(m);
    for (auto corner : {Eigen::AlignedBox2d::BottomLeft, Eigen::AlignedBox2d::BottomRight, Eigen::AlignedBox2d::TopLeft,
                        Eigen::AlignedBox2d::TopRight})
      b.extend(Eigen::Vector2d(R * u.corner(corner) + m.uv_offset));
  }
  return b;
}

std::optional<ScalarRange> scalar_range(const std::vector<PlacedMesh>& meshes, bool vertex) {
  std::optional<ScalarRange> r;
  for (const PlacedMesh& m : meshes) {
    if (!m.mesh) continue;
    const std::optional<ScalarRange> q = vertex ? m.mesh->vertex_scalar_range() : m.mesh->face_scalar_range();
    if (!q) continue;
    if (!r) {
      r = q;
    } else {
      r->min = std::min(r->min, q->min);
      r->max = std::max(r->max, q->max);
    }
  }
  return r;
}

}  // namespace unfurl::render
