#include "core/flatten/energy/fold_barrier.h"

#include <cmath>
#include <limits>

namespace unfurl {

FoldBarrier::Term FoldBarrier::term(double D, double area2, double x0, Shape shape) {
  Term t;
  const double x = D / area2;
  if (!(x < x0)) return t;
  const double y = x / x0, l = std::log(y);
  if (shape == Shape::LogSquared) {
    // phi = A_t l^2 = area2 l^2 / 2, dl/dD = 1 / D.
    t.value = 0.5 * area2 * l * l;
    t.d1 = area2 * l / D;
    t.d2 = area2 * (1 - l) / (D * D);
    return t;
  }
  // phi = (area2 / 2) b(y), dy/dD = 1 / (area2 x0); b = -(y - 1)^2 l,
  // b' = -2 (y - 1) l - (y - 1)^2 / y, b'' = -2 l - 4 (y - 1) / y + (y - 1)^2 / y^2.
  const double z = y - 1;
  const double b = -z * z * l, b1 = -2 * z * l - z * z / y, b2 = -2 * l - 4 * z / y + z * z / (y * y);
  t.value = 0.5 * area2 * b;
  t.d1 = 0.5 * b1 / x0;
  t.d2 = 0.5 * b2 / (area2 * x0 * x0);
  return t;
}

double FoldBarrier::value(const MatrixX2d& U, MatrixX2d* grad) const {
  double b = 0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const int i = F(t, 0), j = F(t, 1), k = F(t, 2);
    const Eigen::Vector2d a = U.row(j) - U.row(i), c = U.row(k) - U.row(i);
    const double D = a.x() * c.y() - a.y() * c.x();
    if (!(D / area2[t] < x0)) continue;
    if (!(D > 0)) return std::numeric_limits<double>::infinity();
    const Term phi = term(D, area2[t], x0, shape);
    b += phi.value;
    if (grad) {
      const double g = phi.d1;  // d phi / dD; dD/du_j = (c_y, -c_x), dD/du_k = (-a_y, a_x)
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
