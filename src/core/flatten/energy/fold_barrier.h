#pragma once
/// A barrier that keeps a minimisation over flat coordinates away from folds without changing its
/// minimum where no triangle is squeezed: for triangles t with doubled surface area 2A_t and flat
/// doubled signed area D_t (x_t = D_t / 2A_t, the share of its area a triangle keeps, y_t = x_t / x0),
///
///   B(U) = sum_t A_t b(x_t),   b = 0 for x >= x0,  +inf for x <= 0, and for 0 < x < x0
///   Smooth:      b(x) = -(y - 1)^2 log(y)   (the barrier of Li et al., "Incremental Potential
///                                            Contact", SIGGRAPH 2020, eq. 6, in the area share),
///   LogSquared:  b(x) = log(y)^2,
///
/// zero on every map whose triangles all keep at least x0 of their area, and infinite at a fold.
/// Smooth is C^2 at x0 (b, b' and b'' all vanish there), so a Newton model of E + B is continuous
/// as a triangle crosses x0; LogSquared is only C^1 (its curvature jumps from 0 to 2 / x0^2), so a
/// Newton step sees a triangle's barrier only once the triangle is inside it. Energies without a
/// barrier of their own (the length-area energy penalises a collapsed triangle by a finite amount)
/// can slide a triangle towards zero area, where a flip-free line search then stalls with ever
/// shorter steps; B makes that slide cost more than it saves. The log-barrier idea of interior-point
/// methods (Nocedal and Wright, Numerical Optimization, 2nd ed., section 19.6), here switched off
/// above x0 so that it leaves the minima with no squeezed triangle unchanged.
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct FoldBarrier {
  enum class Shape { Smooth, LogSquared };
  MatrixX3i F;            ///< triangles (rows index U)
  Eigen::VectorXd area2;  ///< their doubled surface areas 2A_t (#F, > 0)
  double x0 = 0.1;        ///< the share of its area below which a triangle is held
  Shape shape = Shape::Smooth;

  /// One triangle's term phi(D) = A_t b(D / 2A_t) and its derivatives in D.
  struct Term {
    double value = 0, d1 = 0, d2 = 0;
  };
  /// phi, phi' and phi'' of a triangle of doubled surface area `area2` at doubled signed area `D`
  /// (0 < D; all zero for D >= x0 area2).
  static Term term(double D, double area2, double x0, Shape shape);

  /// B(U); with `grad` (#V x 2) given, adds dB/dU to it. +inf when a triangle has D_t <= 0.
  double value(const MatrixX2d& U, MatrixX2d* grad = nullptr) const;
  /// How many triangles keep less than x0 of their area (the barrier acts on them).
  int held(const MatrixX2d& U) const;
};

}  // namespace unfurl
