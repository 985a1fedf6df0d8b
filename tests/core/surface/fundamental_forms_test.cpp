#include "core/surface/fundamental_forms.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/surface/builtin_surfaces.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "core/surface/landscape.h"
#include "core/surface/sphere.h"
#include "core/surface/torus.h"

namespace unfurl {
namespace {

TEST(FundamentalForms, SphereHasKOneOverRSquaredAndUmbilicPoints) {
  const double R = 37;
  const SurfacePtr s = make_sphere({R, 90});
  for (double lat : {-1.2, -0.3, 0.0, 0.8, 1.5}) {
    for (double lon : {0.1, 2.0, 5.0}) {
      const FundamentalForms f = fundamental_forms(*s, lon, lat);
      EXPECT_NEAR(f.E, R * R * std::cos(lat) * std::cos(lat), 1e-9);
      EXPECT_NEAR(f.F, 0, 1e-9);
      EXPECT_NEAR(f.G, R * R, 1e-9);
      EXPECT_NEAR(gaussian_curvature(f), 1 / (R * R), 1e-12);
      // Outward normal (x_u x x_v points away from the centre): H = -1/R.
      EXPECT_NEAR(mean_curvature(f), -1 / R, 1e-12);
      const Eigen::Vector2d k = principal_curvatures(f);
      EXPECT_NEAR(k[0], -1 / R, 1e-7);
      EXPECT_NEAR(k[1], -1 / R, 1e-7);
      EXPECT_EQ(classify_point(f), PointClass::Elliptic);
    }
  }
}

TEST(FundamentalForms, CurvatureAtThePoleTakesTheLimit) {
  const SurfacePtr s = make_sphere({10, 90});
  const FundamentalForms f = fundamental_forms(*s, 0.3, std::numbers::pi / 2);
  EXPECT_NEAR(gaussian_curvature(f), 0.01, 1e-6);
}

TEST(FundamentalForms, CylinderIsParabolicWithKZero) {
  const double R = 25;
  const SurfacePtr s = make_cylinder({R, 80, 360});
  for (double u : {0.0, 1.0, 4.0}) {
    const FundamentalForms f = fundamental_forms(*s, u, 33.0);
    EXPECT_NEAR(gaussian_curvature(f), 0, 1e-15);
    EXPECT_NEAR(std::abs(mean_curvature(f)), 1 / (2 * R), 1e-14);
    EXPECT_EQ(classify_point(f), PointClass::Parabolic);
  }
}

TEST(FundamentalForms, ConeIsParabolicWithKZeroAndKnownMeanCurvature) {
  const ConeParams p{100, 25, 0.1, 360};
  const SurfacePtr s = make_cone(p);
  const double a = p.half_angle_deg * std::numbers::pi / 180;
  for (double t : {20.0, 60.0, 100.0}) {
    const FundamentalForms f = fundamental_forms(*s, 1.0, t);
    EXPECT_NEAR(gaussian_curvature(f), 0, 1e-15);
    // The circle of radius t sin(a) has normal curvature cos(a) / (t sin(a)) ... halved for H.
    EXPECT_NEAR(std::abs(mean_curvature(f)), std::cos(a) / (2 * t * std::sin(a)), 1e-12);
    EXPECT_EQ(classify_point(f), PointClass::Parabolic);
  }
}

TEST(FundamentalForms, TorusMatchesTheClosedForm) {
  const TorusParams p{60, 20};
  const SurfacePtr s = make_torus(p);
  for (double v = 0; v < 6.2; v += 0.37) {
    const FundamentalForms f = fundamental_forms(*s, 0.5, v);
    const double K = std::cos(v) / (p.tube * (p.radius + p.tube * std::cos(v)));
    EXPECT_NEAR(gaussian_curvature(f), K, 1e-14);
    const double H = (p.radius + 2 * p.tube * std::cos(v)) / (2 * p.tube * (p.radius + p.tube * std::cos(v)));
    EXPECT_NEAR(std::abs(mean_curvature(f)), H, 1e-13);
  }
  EXPECT_EQ(classify_point(fundamental_forms(*s, 0.5, 0.0)), PointClass::Elliptic);
  EXPECT_EQ(classify_point(fundamental_forms(*s, 0.5, std::numbers::pi)), PointClass::Hyperbolic);
  EXPECT_EQ(classify_point(fundamental_forms(*s, 0.5, std::numbers::pi / 2)), PointClass::Parabolic);
}

TEST(FundamentalForms, LandscapeCurvatureMatchesTheMongePatchFormula) {
  // For a height field z = h(x,y): K = (h_xx h_yy - h_xy^2) / (1 + h_x^2 + h_y^2)^2.
  const SurfacePtr s = make_landscape({});
  for (double x : {-60.0, -5.0, 30.0}) {
    for (double y : {-40.0, 0.0, 25.0}) {
      const SurfaceDerivatives d = s->derivatives(x, y);
      const double hx = d.xu.z(), hy = d.xv.z(), hxx = d.xuu.z(), hxy = d.xuv.z(), hyy = d.xvv.z();
      const double w = 1 + hx * hx + hy * hy;
      EXPECT_NEAR(gaussian_curvature(fundamental_forms(*s, x, y)), (hxx * hyy - hxy * hxy) / (w * w), 1e-12);
    }
  }
}

// At the poles of the hemisphere x_u nearly vanishes (E ~ 1e-29 mm^2 while G = R^2): a test on
// L, M, N against E, G would call the point parabolic; the principal curvatures say elliptic.
TEST(FundamentalForms, PointClassDoesNotDependOnTheParameterisation) {
  const SurfacePtr s = make_builtin_surface("hemisphere");
  const ParamDomain d = s->domain();
  for (double v : {d.v0, d.v1, 0.5 * (d.v0 + d.v1)})
    EXPECT_EQ(classify_point(fundamental_forms(*s, d.u0, v)), PointClass::Elliptic) << v;
  FundamentalForms f;  // a cylinder of radius 10 with u scaled by 1e6: E = 1e12 R^2
  f.E = 1e12 * 100;
  f.G = 1;
  f.L = -1e12 * 10;
  EXPECT_EQ(classify_point(f), PointClass::Parabolic);
}

TEST(FundamentalForms, PlaneIsFlat) {
  FundamentalForms f;
  f.E = 1;
  f.G = 1;
  EXPECT_EQ(classify_point(f), PointClass::Flat);
  EXPECT_STREQ(to_string(PointClass::Flat), "flat");
}

}  // namespace
}  // namespace unfurl
