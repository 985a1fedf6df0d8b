#pragma once
/// A triangle mesh in libigl's layout: positions V (#V x 3), faces F (#F x 3, counter-clockwise seen
/// from outside), and optional per-corner texture coordinates UV (#UV x 2) indexed by FUV (#F x 3).
/// Seams are where two faces sharing a 3D edge use different UV indices on it (see topology.h).
/// Units: millimetres for V, millimetres for flat UV coordinates (parameter units for Catmull's).
#include <Eigen/Core>

namespace unfurl {

using MatrixX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatrixX2d = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
using MatrixX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct TriMesh {
  MatrixX3d V;    ///< #V x 3 vertex positions
  MatrixX3i F;    ///< #F x 3 vertex indices per triangle
  MatrixX2d UV;   ///< #UV x 2 texture coordinates (may be empty)
  MatrixX3i FUV;  ///< #F x 3 indices into UV per corner (empty iff UV is empty)

  int num_vertices() const { return static_cast<int>(V.rows()); }
  int num_faces() const { return static_cast<int>(F.rows()); }
  bool has_uv() const { return UV.rows() > 0 && FUV.rows() == F.rows(); }
};

}  // namespace unfurl
