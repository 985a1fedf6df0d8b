#include "core/flatten/energy/fold_barrier.h"

#include <cmath>
#include <limits>

namespace unfurl {

double FoldBarrier::value(const MatrixX2d& U, MatrixX2d* grad) const {
  double b = 0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const int i = F(t, 0), j = F(t, 1), k = F(t, 2);
    const Eigen::Vector2d a = U.row(j) - U.row(i), c = U.row(k) - U.row(i);
    const double D = a.x() * c.y() - a.y() * c.x(), x = D / area2[t];
    if (x >= x0) continue;
    if (!(x > 0)) return std::numeric_limits<double>::infinity();
    const double l = std::log(x / x0);
    b += 0.5 * area2[t] * l * l;
    if (grad) {
      const double g = l / x;  // d(A_t b(x))/dD = A_t b'(x) / 2A_t = b'(x) / 2 = log(x / x0) / x
      const Eigen::Vector2d gj(g * c.y(), -g * c.x()), gk(-g * a.y(), g * a.x());
      grad->row(j) += gj;
      grad->row(k) += gk;
      grad->row(i) -= gj + gk;
    }
  }
  return b;
}

int FoldBarrier::held(const MatrixX2d& U) const {
  int n = 0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector2d a = U.row(F(t, 1)) - U.row(F(t, 0)), c = U.row(F(t, 2)) - U.row(F(t, 0));
    n += (a.x() * c.y() - a.y() * c.x()) / area2[t] < x0 ? 1 : 0;
  }
  return n;
}

}  // namespace unfurl
