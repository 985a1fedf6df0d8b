#include "core/flatten/energy/flip_free_step.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace unfurl {

double smallest_positive_root(double c0, double c1, double c2) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!(c0 > 0)) return 0;
  if (c2 == 0) return c1 < 0 ? -c0 / c1 : inf;
  const double disc = c1 * c1 - 4 * c0 * c2;
  if (disc < 0) {  // then c2 > 0 and the minimum, -disc / (4 c2) at s = -c1 / (2 c2), is positive
    // A minimum that rounding may have lifted off zero (a double root, 1e-12 of c1^2) counts as a root.
    return c1 < 0 && disc >= -1e-12 * c1 * c1 ? -c1 / (2 * c2) : inf;
  }
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  // q != 0 here: q = 0 needs c1 = 0 and disc = 0, that is c0 c2 = 0.
  double best = inf;
  for (const double r : {q / c2, c0 / q})
    if (r > 0) best = std::min(best, r);
  return best;
}

namespace {

// The bound over every triangle (all_held) or over the triangles positive at U alone.
double step_bound(const MatrixX3i& F, const MatrixX2d& U, const MatrixX2d& dU, bool all_held, const char* what) {
  if (U.rows() != dU.rows()) {
    throw InvalidInput(
        error_message(what, "U has " + std::to_string(U.rows()) + " rows, dU " + std::to_string(dU.rows())));
  }
  const Eigen::Index n = U.rows();
  double t = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n) {
      throw InvalidInput(
          error_message(what, "face " + std::to_string(f) + " has a vertex outside 0.." + std::to_string(n - 1)));
    }
    const double e1x = U(b, 0) - U(a, 0), e1y = U(b, 1) - U(a, 1);
    const double e2x = U(c, 0) - U(a, 0), e2y = U(c, 1) - U(a, 1);
    const double d1x = dU(b, 0) - dU(a, 0), d1y = dU(b, 1) - dU(a, 1);
    const double d2x = dU(c, 0) - dU(a, 0), d2y = dU(c, 1) - dU(a, 1);
    const double c0 = e1x * e2y - e1y * e2x;
    if (!all_held && !(c0 > 0)) continue;
    const double c1 = e1x * d2y - e1y * d2x + d1x * e2y - d1y * e2x;
    const double c2 = d1x * d2y - d1y * d2x;
    t = std::min(t, smallest_positive_root(c0, c1, c2));
    if (t == 0) return 0;
  }
  return t;
}

}  // namespace

double max_flip_free_step(const MatrixX3i& F, const MatrixX2d& U, const MatrixX2d& dU) {
  return step_bound(F, U, dU, true, "max_flip_free_step");
}

double max_step_keeping_positive(const MatrixX3i& F, const MatrixX2d& U, const MatrixX2d& dU) {
  return step_bound(F, U, dU, false, "max_step_keeping_positive");
}

}  // namespace unfurl
