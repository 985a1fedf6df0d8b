#include "core/surface/jet.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unfurl {
namespace {

// f(u,v) = exp(sin(u) * v) / sqrt(1 + u^2 v^2) + pow(u + 2, 2.5) * log(v + 3)
Jet composite(const Jet& u, const Jet& v) {
  return exp(sin(u) * v) / sqrt(1.0 + u * u * v * v) + pow(u + 2.0, 2.5) * log(v + 3.0);
}
double composite(double u, double v) { return composite(Jet(u), Jet(v)).f; }

TEST(Jet, MatchesCentralFiniteDifferencesToSecondOrder) {
  const double u = 0.7, v = -0.4, h = 1e-4;
  const Jet j = composite(Jet::var_u(u), Jet::var_v(v));
  EXPECT_NEAR(j.f, composite(u, v), 1e-15);
  EXPECT_NEAR(j.fu, (composite(u + h, v) - composite(u - h, v)) / (2 * h), 1e-7);
  EXPECT_NEAR(j.fv, (composite(u, v + h) - composite(u, v - h)) / (2 * h), 1e-7);
  EXPECT_NEAR(j.fuu, (composite(u + h, v) - 2 * composite(u, v) + composite(u - h, v)) / (h * h), 1e-5);
  EXPECT_NEAR(j.fvv, (composite(u, v + h) - 2 * composite(u, v) + composite(u, v - h)) / (h * h), 1e-5);
  const double fuv = (composite(u + h, v + h) - composite(u + h, v - h) - composite(u - h, v + h) +
                      composite(u - h, v - h)) / (4 * h * h);
  EXPECT_NEAR(j.fuv, fuv, 1e-5);
}

TEST(Jet, ProductRuleIsExactForPolynomials) {
  // f = u^2 v^3: f_uv = 6 u v^2 exactly.
  const Jet u = Jet::var_u(1.5), v = Jet::var_v(-2.0);
  const Jet f = u * u * v * v * v;
  EXPECT_DOUBLE_EQ(f.f, 2.25 * -8.0);
  EXPECT_DOUBLE_EQ(f.fu, 2 * 1.5 * -8.0);
  EXPECT_DOUBLE_EQ(f.fv, 2.25 * 3 * 4.0);
  EXPECT_DOUBLE_EQ(f.fuu, 2 * -8.0);
  EXPECT_DOUBLE_EQ(f.fuv, 6 * 1.5 * 4.0);
  EXPECT_DOUBLE_EQ(f.fvv, 2.25 * 6 * -2.0);
}

}  // namespace
}  // namespace unfurl
