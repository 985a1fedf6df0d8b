#include "core/surface/revolution_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "core/surface/fundamental_forms.h"
#include "core/surface/sphere.h"

namespace unfurl {
namespace {

const RevolutionSurface& as_revolution(const SurfacePtr& s) { return dynamic_cast<const RevolutionSurface&>(*s); }

// Theorem 3 of Azariadis and Sapidis 2005: a revolved surface is developable iff r'' = 0 (arc length).
TEST(RevolutionCriterion, ConeAndCylinderHaveZeroResidual) {
  for (const SurfacePtr& s : {make_cone({100, 40, 0.1, 360}), make_cylinder({30, 50, 360})}) {
    const Profile& p = as_revolution(s).profile();
    for (double t = p.t0; t <= p.t1; t += (p.t1 - p.t0) / 7) {
      EXPECT_NEAR(revolution_developability_residual(p, t), 0, 1e-15) << s->name();
    }
  }
}

TEST(RevolutionCriterion, SphereResidualGivesGaussianCurvatureByEquation18) {
  const double R = 20;
  const SurfacePtr s = make_sphere({R, 80});
  const Profile& p = as_revolution(s).profile();
  for (double lat : {-1.0, -0.2, 0.5, 1.2}) {
    const double r = profile_derivatives(p, lat).r;
    const double rss = revolution_developability_residual(p, lat);
    EXPECT_LT(rss, 0);  // not developable
    EXPECT_NEAR(-rss / r, gaussian_curvature(fundamental_forms(*s, 0.4, lat)), 1e-12);
  }
}

TEST(RevolutionCriterion, NonArcLengthProfileStillGivesEquation18) {
  // A vase-like profile with a non-unit-speed parameter: r = 20 + 5 sin(t), z = 3 t^1.5 (t > 0).
  Profile p{[](const Jet& t) { return 20.0 + 5.0 * sin(t); }, [](const Jet& t) { return 3.0 * pow(t, 1.5); }, 0.5, 6};
  RevolutionSurface s("vase", p);
  for (double t : {0.7, 2.0, 3.3, 5.1}) {
    const double r = profile_derivatives(p, t).r;
    EXPECT_NEAR(-revolution_developability_residual(p, t) / r, gaussian_curvature(fundamental_forms(s, 1.0, t)),
                1e-12);
  }
}

TEST(RevolutionSurface, FullTurnIsPeriodicInU) {
  EXPECT_TRUE(make_cylinder({})->domain().periodic_u);
  EXPECT_FALSE(make_cylinder({10, 10, 180})->domain().periodic_u);
  EXPECT_FALSE(make_hemisphere({})->domain().periodic_u);
}

TEST(RevolutionSurface, RejectsMissingOrEmptyProfile) {
  EXPECT_THROW(RevolutionSurface("x", Profile{}), InvalidInput);
  Profile p{[](const Jet& t) { return t; }, [](const Jet& t) { return t; }, 1, 1};
  EXPECT_THROW(RevolutionSurface("x", p), InvalidInput);
}

}  // namespace
}  // namespace unfurl
