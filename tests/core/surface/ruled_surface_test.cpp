#include "core/surface/ruled_surface.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/surface/fundamental_forms.h"

namespace unfurl {
namespace {

// Four ruled surfaces of eq. 10: three developable (cylinder, cone, the tangent developable of a
// helix) and two that are not (hyperboloid of one sheet, hyperbolic paraboloid).
RuledDefinition cylinder() {
  return {[](const Jet& u) { return JetPoint{40 * cos(u), 40 * sin(u), Jet(0)}; },
          [](const Jet&) { return JetPoint{Jet(0), Jet(0), Jet(1)}; }, 0, 6, 0, 100};
}
RuledDefinition cone() {
  return {[](const Jet&) { return JetPoint{Jet(0), Jet(0), Jet(90)}; },
          [](const Jet& u) { return JetPoint{cos(u), sin(u), Jet(-1.5)}; }, 0, 6, 5, 60};
}
RuledDefinition helix_tangents() {  // n = helix, q = n'
  return {[](const Jet& u) { return JetPoint{30 * cos(u), 30 * sin(u), 12 * u}; },
          [](const Jet& u) { return JetPoint{-30 * sin(u), 30 * cos(u), Jet(12)}; }, 0, 6, 0.1, 2};
}
RuledDefinition hyperboloid() {  // q = n' + c z: [n', q, q'] = -a^2 c
  return {[](const Jet& u) { return JetPoint{30 * cos(u), 30 * sin(u), Jet(0)}; },
          [](const Jet& u) { return JetPoint{-30 * sin(u), 30 * cos(u), Jet(20)}; }, 0, 6, -1, 1};
}
RuledDefinition saddle() {  // z = x y: n = (u, 0, 0), q = (0, 1, u)
  return {[](const Jet& u) { return JetPoint{u, Jet(0), Jet(0)}; },
          [](const Jet& u) { return JetPoint{Jet(0), Jet(1), u}; }, -1, 1, -1, 1};
}

double max_abs_k_on_ruling(const RuledSurface& s, double u) {
  const ParamDomain d = s.domain();
  double k = 0;
  for (int j = 0; j <= 10; ++j)
    k = std::max(k, std::abs(gaussian_curvature(fundamental_forms(s, u, d.v0 + (d.v1 - d.v0) * j / 10.0))));
  return k;
}

TEST(RuledCriterion, DevelopableRuledSurfacesHaveZeroTripleProductAndZeroK) {
  for (const RuledDefinition& def : {cylinder(), cone(), helix_tangents()}) {
    const RuledSurface s("ruled", def);
    for (double u : {0.3, 1.7, 4.1}) {
      EXPECT_NEAR(ruled_developability_residual(def, u).normalised, 0, 1e-14) << u;
      EXPECT_LT(max_abs_k_on_ruling(s, u), 1e-15) << u;
    }
  }
}

TEST(RuledCriterion, NonDevelopableRuledSurfacesHaveTheirTripleProductAndNegativeK) {
  EXPECT_NEAR(ruled_developability_residual(hyperboloid(), 0.8).triple, -30.0 * 30 * 20, 1e-9);
  EXPECT_NEAR(ruled_developability_residual(saddle(), 0.4).triple, 1, 1e-15);
  for (const RuledDefinition& def : {hyperboloid(), saddle()}) {
    const RuledSurface s("ruled", def);
    for (double u : {-0.5, 0.3, 0.9}) {
      EXPECT_GT(std::abs(ruled_developability_residual(def, u).normalised), 0.1);
      const FundamentalForms f = fundamental_forms(s, u, 0.25);
      EXPECT_LT(gaussian_curvature(f), 0);
      EXPECT_EQ(classify_point(f), PointClass::Hyperbolic);
    }
  }
}

// On a ruled surface x_vv = 0, so N = 0 and K = -M^2 / (EG - F^2) with M = [n', q, q'] / W,
// W = |x_u x x_v|: K = -[n', q, q']^2 / (EG - F^2)^2, which ties Theorem 2 to Theorem 1 pointwise.
TEST(RuledCriterion, TripleProductGivesGaussianCurvatureEverywhere) {
  for (const RuledDefinition& def : {hyperboloid(), saddle(), helix_tangents()}) {
    const RuledSurface s("ruled", def);
    for (double u : {0.2, 0.7})
      for (double t : {0.1, 0.5, 0.9}) {
        const double v = def.v0 + t * (def.v1 - def.v0);
        const FundamentalForms f = fundamental_forms(s, u, v);
        const double w2 = f.E * f.G - f.F * f.F;
        const double triple = ruled_developability_residual(def, u).triple;
        EXPECT_NEAR(gaussian_curvature(f), -triple * triple / (w2 * w2), 1e-12 * (1 + std::abs(gaussian_curvature(f))));
      }
  }
}

TEST(RuledSurface, RejectsMissingFunctionsOrEmptyRanges) {
  RuledDefinition d = saddle();
  d.generatrix = nullptr;
  EXPECT_THROW(RuledSurface("bad", d), InvalidInput);
  d = saddle();
  d.v1 = d.v0;
  EXPECT_THROW(RuledSurface("bad", d), InvalidInput);
}

}  // namespace
}  // namespace unfurl
