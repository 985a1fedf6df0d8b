#pragma once
/// Per-triangle affine distortion of a flattening (Azariadis and Sapidis 2005, section 3.1-3.2).
/// For each triangle, f maps the 3D triangle, written in its Gram-Schmidt frame L (eqs. 21, 23),
/// onto its flat image (eq. 25); the singular values d_p >= d_q of f are the half axes of the
/// ellipse a unit circle becomes (Theorem 6, Remark 1), computed by a closed-form 2x2 SVD.
/// The flat image is taken in the texture plane's own axes rather than a second Gram-Schmidt frame
/// (eq. 22), so that a flipped (mirrored) image keeps its negative determinant; d_p, d_q are the
/// same either way and phi is measured from the texture u axis.
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Closed-form SVD of a 2x2 matrix f = R(phi) diag(s1, s2) R(theta), s1 >= |s2|, det f = s1 * s2.
struct Svd2 {
  double s1 = 0;   ///< d_p, largest singular value
  double s2 = 0;   ///< signed smallest singular value: d_q = |s2|, s2 < 0 iff f mirrors
  double phi = 0;  ///< direction of the major axis of the image ellipse (radians, eq. 32)
};
Svd2 svd2(const Eigen::Matrix2d& f);

/// The affine map f of eq. 25 from a 3D triangle (A, B, C) to its flat image (a, b, c).
/// Returns false (and leaves f untouched) when the 3D triangle is degenerate.
bool triangle_affine_map(const Eigen::Vector3d& A, const Eigen::Vector3d& B, const Eigen::Vector3d& C,
                         const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                         Eigen::Matrix2d& f);

/// Per-triangle fields, #F each. Degenerate 3D triangles get d_p = d_q = 0 and flag 2; flat images
/// of zero area get d_q = 0 and flag 2; mirrored images flag 1; others 0.
struct AffineDistortion {
  Eigen::VectorXd dp, dq, phi;  ///< d_p >= d_q >= 0 (eqs. 33-34), phi in radians
  Eigen::VectorXd det;          ///< signed d_p d_q (Remark 3): area ratio, negative when flipped
  Eigen::VectorXd area3d;       ///< 3D triangle areas, mm^2
  Eigen::VectorXi flag;         ///< 0 ok, 1 flipped, 2 degenerate
};

/// d_p, d_q, phi and det for every triangle of `mesh` against its UVs scaled by `uv_scale`.
/// Throws InvalidInput if the mesh has no UVs or indices out of range.
AffineDistortion affine_distortion(const TriMesh& mesh, double uv_scale = 1.0);

}  // namespace unfurl
