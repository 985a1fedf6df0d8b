#pragma once
/// A barrier that keeps a minimisation over flat coordinates away from folds without changing its
/// minimum where no triangle is squeezed: for triangles t with doubled surface area 2A_t and flat
/// doubled signed area D_t (x_t = D_t / 2A_t, the share of its area a triangle keeps),
///
///   B(U) = sum_t A_t b(x_t),   b(x) = log(x / x0)^2 for 0 < x < x0,  0 for x >= x0,  +inf for x <= 0,
///
/// C^1, zero on every map whose triangles all keep at least x0 of their area, and infinite at a fold.
/// Energies without a barrier of their own (the length-area energy penalises a collapsed triangle by
/// a finite amount) can slide a triangle towards zero area, where a flip-free line search then
/// stalls with ever shorter steps; B makes that slide cost more than it saves. The log-barrier idea
/// of interior-point methods (Nocedal and Wright, Numerical Optimization, 2nd ed., section 19.6),
/// here switched off above x0 so that it leaves the minima with no squeezed triangle unchanged.
#include <Eigen/Core>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct FoldBarrier {
  MatrixX3i F;            ///< triangles (rows index U)
  Eigen::VectorXd area2;  ///< their doubled surface areas 2A_t (#F, > 0)
  double x0 = 0.1;        ///< the share of its area below which a triangle is held

  /// B(U); with `grad` (#V x 2) given, adds dB/dU to it. +inf when a triangle has D_t <= 0.
  double value(const MatrixX2d& U, MatrixX2d* grad = nullptr) const;
  /// How many triangles keep less than x0 of their area (the barrier acts on them).
  int held(const MatrixX2d& U) const;
};

}  // namespace unfurl
