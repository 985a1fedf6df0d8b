#pragma once
/// The symmetric Dirichlet energy of a flat map of a triangle mesh (Smith and Schaefer 2015, eq. 2;
/// Schreiner, Asirvatham, Praun and Hoppe 2004):
///
///   E(U) = sum_t A_t psi(J_t),   psi(J) = |J|_F^2 + |J^-1|_F^2 = s1^2 + s1^-2 + s2^2 + s2^-2,
///
/// J_t the Jacobian of triangle t's affine map from its own plane (triangle_frame.h) to the UVs, s1,
/// s2 its singular values, A_t its area. psi >= 4 with equality exactly for a rotation, and it grows
/// without bound as a triangle collapses (det J -> 0+), so E is finite only for maps without flipped
/// or degenerate triangles. For a 2x2 J, |J^-1|_F = |J|_F / |det J|, so psi = |J|_F^2 (1 + det(J)^-2).
/// Its Hessian is made positive semi-definite per triangle by clamping the negative eigenvalues of
/// the 4x4 Hessian in J (projected Newton: Teran, Sifakis, Irving and Fedkiw 2005), in closed form
/// (Smith, de Goes and Kim 2019: only the twist eigenvalue of psi can be negative), then pulled back
/// to the triangle's six UV coordinates.
#include <Eigen/Core>
#include <Eigen/Sparse>
#include <array>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// psi(J) above; +infinity when det J <= 0.
double symmetric_dirichlet_density(const Eigen::Matrix2d& J);

/// The gradient of psi in vec(J) = (J00, J10, J01, J11) (column-major) and its Hessian there with the
/// negative eigenvalues set to 0. Precondition: det J > 0.
void symmetric_dirichlet_derivatives(const Eigen::Matrix2d& J, Eigen::Vector4d& gradient, Eigen::Matrix4d& hessian);

/// E above over the faces of a mesh that have area (faces_with_area; the others are left out), set up
/// once from the 3D positions; evaluated for any UVs (#V x 2, one per vertex of F).
class SymmetricDirichletEnergy {
 public:
  /// Rest shapes of the faces of `mesh` with area. F must index V.
  explicit SymmetricDirichletEnergy(const TriMesh& mesh);

  /// E(U), mm^2; +infinity when a face in the energy has signed flat area <= 0.
  double value(const MatrixX2d& U) const;
  /// The factor s > 0 that minimises E(s U): with a = sum_t A_t |J_t|^2 and b = sum_t A_t |J_t^-1|^2,
  /// E(s U) = s^2 a + b / s^2, least at s = (b / a)^(1/4). 1 when a face is flipped or there is none.
  double best_scale(const MatrixX2d& U) const;
  /// The gradient of E in the UVs (#V x 2) and the projected Hessian (2 #V x 2 #V, unknown 2v + c
  /// for coordinate c of vertex v) with the sparsity of the faces in the energy, both at U (no face
  /// flipped). The Hessian's pattern is the same for every U: a solver can reuse its analysis.
  void derivatives(const MatrixX2d& U, MatrixX2d& gradient, Eigen::SparseMatrix<double>& hessian) const;

  double surface_area() const { return total_area_; }  ///< sum of A_t over the faces in the energy
  int faces_left_out() const { return dropped_; }      ///< faces without area, not in the energy

 private:
  struct Face {
    std::array<int, 3> v;
    Eigen::Matrix2d inv_rest;  // (x1 - x0, x2 - x0)^-1 in the face's plane
    double area;
  };
  std::vector<Face> faces_;
  std::vector<int> slot_;  // per face, the 36 positions of its 6x6 block in the Hessian's values
  Eigen::SparseMatrix<double> pattern_;
  double total_area_ = 0;
  int dropped_ = 0;
};

}  // namespace unfurl
