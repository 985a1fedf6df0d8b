#pragma once
/// A positive semi-definite stand-in for the Hessian of the length-area energy E (length_area_energy.h,
/// Azariadis and Sapidis 2005, eqs. 38-40) plus the fold barrier B (fold_barrier.h), for the damped
/// Newton steps of flip_free_newton.h. E is a sum of weighted squared residuals, each quadratic in the
/// flat points, so its Gauss-Newton matrix J^T W J (Nocedal and Wright, Numerical Optimization, 2nd
/// ed., section 10.3) is positive semi-definite by construction; per term:
///
/// - edge (i, j), c_e s^2 with s = |d|^2 - L^2, d = m_i - m_j, c_e = 4 a / L^2: the exact Hessian in d
///   is c_e (8 d d^T + 4 s I), eigenvalues c_e (8 |d|^2 + 4 s) along d and 4 c_e s across, negative
///   across a compressed edge. Kept: c_e (8 d d^T + 4 max(s, 0) I), the exact Hessian of a stretched
///   edge and Gauss-Newton's 2 c_e grad s grad s^T of a compressed one;
/// - triangle t, f(D) = c_t (D - 2A_t)^2 with D the signed doubled flat area, c_t = 3 (1 - a) / (2A_t),
///   plus the barrier's A_t log(x / x0)^2 (x = D / 2A_t < x0): the exact Hessian is
///   f''(D) grad D grad D^T + f'(D) H_det, H_det the determinant's Hessian, in the triangle's edge
///   vectors (e1, e2) the matrix M = [[0, R], [R^T, 0]] (R the quarter turn) with M^2 = I, so
///   eigenvalues +-1 and projectors P+- = (I +- M) / 2. Kept: f'' grad D grad D^T (f'' = 2 c_t plus
///   the barrier's 2A_t (1 - log(x / x0)) / D^2, both positive) and the positive part of f' H_det,
///   |f'| P_sign(f'); its negative part is dropped (Gauss-Newton keeps neither).
///
/// With Curvature::Exact nothing is dropped: the matrix is the exact Hessian of E + B (compressed
/// edges' c_e 4 s I and all of f' H_det kept), indefinite wherever E curves down; for the damped
/// Newton steps of flip_free_newton.h near a minimum, where the dropped parts keep the projected
/// model stiffer than E + B and its steps short (a linear tail).
///
/// At an isometric development (every s = 0 and D = 2A, so the barrier is zero) the matrix is E's
/// exact Hessian. Stored as the lower triangle (diagonal included) of the 2 #V x 2 #V matrix,
/// unknown 2v + c for coordinate c of vertex v, with the pattern of the used triangles' vertex
/// adjacency and every diagonal entry, the same for every U: a solver analyses it once.
#include <Eigen/SparseCore>
#include <vector>

#include "core/flatten/energy/fold_barrier.h"
#include "core/flatten/energy/length_area_energy.h"

namespace unfurl {

class LengthAreaHessian {
 public:
  /// The pattern and the positions of every edge's and triangle's block in it, for `E` (kept by
  /// reference: it must outlive this object).
  explicit LengthAreaHessian(const LengthAreaEnergy& E);

  /// Projected (positive semi-definite, the parts above dropped) or the exact Hessian.
  enum class Curvature { Projected, Exact };

  /// The matrix above at `U` (#V x 2), the barrier term over E.faces() with their areas
  /// E.face_area2(), share `barrier_x0` (0: no barrier; a triangle with D <= 0 adds nothing) and
  /// `shape` (fold_barrier.h). `H` gets the pattern (lower triangle) and the values.
  void assemble(const MatrixX2d& U, double barrier_x0, FoldBarrier::Shape shape, Curvature curvature,
                Eigen::SparseMatrix<double>& H) const;
  /// The projected matrix with the log-squared barrier of share `barrier_x0`.
  void assemble(const MatrixX2d& U, double barrier_x0, Eigen::SparseMatrix<double>& H) const {
    assemble(U, barrier_x0, FoldBarrier::Shape::LogSquared, Curvature::Projected, H);
  }

 private:
  const LengthAreaEnergy& E_;
  Eigen::SparseMatrix<double> pattern_;  ///< lower triangle, values 0
  std::vector<int> edge_slot_;           ///< per edge, 10 positions (lower pairs of its 4 unknowns)
  std::vector<int> face_slot_;           ///< per triangle, 21 positions (lower pairs of its 6 unknowns)
};

}  // namespace unfurl
