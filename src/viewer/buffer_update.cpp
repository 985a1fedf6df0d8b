#include "buffer_update.h"

namespace unfurl::viewer {

BufferUpdate plan_buffer_update(const TriMesh& old_mesh, const Eigen::VectorXi& old_piece, const TriMesh& new_mesh,
                                const Eigen::VectorXi& new_piece) {
  BufferUpdate u;
  const bool same_shape = old_mesh.V.rows() == new_mesh.V.rows() && old_mesh.F.rows() == new_mesh.F.rows() &&
                          old_mesh.FUV.rows() == new_mesh.FUV.rows() && old_mesh.UV.rows() == new_mesh.UV.rows() &&
                          old_piece.size() == new_piece.size();
  if (!same_shape || new_mesh.F.rows() == 0 || old_mesh.V != new_mesh.V || old_mesh.F != new_mesh.F ||
      old_mesh.FUV != new_mesh.FUV || old_piece != new_piece)
    return u;  // full
  int first = -1, last = -1;
  for (Eigen::Index r = 0; r < new_mesh.UV.rows(); ++r) {
    if (old_mesh.UV.row(r) != new_mesh.UV.row(r)) {
      if (first < 0) first = static_cast<int>(r);
      last = static_cast<int>(r);
    }
  }
  if (first < 0) {
    u.kind = BufferUpdate::Kind::none;
    return u;
  }
  u.kind = BufferUpdate::Kind::uv_span;
  u.first_uv = first;
  u.count = last - first + 1;
  return u;
}

}  // namespace unfurl::viewer
