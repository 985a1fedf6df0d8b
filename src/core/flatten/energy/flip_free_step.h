#pragma once
/// The flip-free step bound of a line search over flat coordinates (Smith and Schaefer, "Bijective
/// parameterization with free boundaries", SIGGRAPH 2015, section 4.1): along U + s dU the doubled
/// signed area of triangle (a, b, c) is the quadratic
///
///   2 A(s) = det(e1 + s d1, e2 + s d2) = det(e1, e2) + s (det(e1, d2) + det(d1, e2)) + s^2 det(d1, d2),
///
/// e1 = u_b - u_a, e2 = u_c - u_a, d1 = du_b - du_a, d2 = du_c - du_a; a line search that stays below
/// its smallest positive root over all triangles never flips or collapses one.
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The smallest positive root of c0 + c1 s + c2 s^2 (infinity when there is none), by the
/// cancellation-free form of the quadratic formula (roots q / c2 and c0 / q, q = -(c1 + sign(c1)
/// sqrt(c1^2 - 4 c0 c2)) / 2); for c0 <= 0 returns 0 (the polynomial has already reached zero). A
/// positive minimum within 1e-12 c1^2 of zero (a double root that rounding lifted) counts as a root.
double smallest_positive_root(double c0, double c1, double c2);

/// The largest t in (0, inf] such that no triangle of F has signed area reaching zero along
/// U + s dU for s in [0, t) (the minimum over triangles of smallest_positive_root of 2 A(s) above);
/// infinity when no triangle ever degenerates along the ray, 0 when a triangle already has signed
/// area <= 0 at U. U and dU are #V x 2 and F indexes them (#F x 3, counter-clockwise = positive).
/// Throws InvalidInput when the shapes differ or an index is outside U.
double max_flip_free_step(const MatrixX3i& F, const MatrixX2d& U, const MatrixX2d& dU);

/// The same bound over the triangles positive at U alone: those already clockwise or collapsed at U
/// (a method's own folds) are not held. Infinity when no triangle is positive. Throws as above.
double max_step_keeping_positive(const MatrixX3i& F, const MatrixX2d& U, const MatrixX2d& dU);

}  // namespace unfurl
