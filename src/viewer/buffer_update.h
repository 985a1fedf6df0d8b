#pragma once
/// Issue 5: re-flattening one piece should rewrite only its part of the GPU buffers. This decides,
/// from the previous and the new flattening (CPU side, no GL), what the upload must be.
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl::viewer {

struct BufferUpdate {
  enum class Kind {
    none,     ///< identical: nothing to upload
    uv_span,  ///< same V, F, FUV and pieces: rewrite UV rows [first_uv, first_uv + count) only
    full,     ///< the triangles changed: upload the whole mesh again
  };
  Kind kind = Kind::full;
  int first_uv = 0;
  int count = 0;
};

/// Compares two flattenings' meshes and per-face pieces; UVs are compared exactly.
BufferUpdate plan_buffer_update(const TriMesh& old_mesh, const Eigen::VectorXi& old_piece, const TriMesh& new_mesh,
                                const Eigen::VectorXi& new_piece);

}  // namespace unfurl::viewer
