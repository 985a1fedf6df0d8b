#include "core/surface/shoe_last.h"

#include <gtest/gtest.h>

#include "core/surface/sampled_grid.h"

namespace unfurl {
namespace {

Eigen::Vector3d extent(const SampledGrid& g) { return (g.M.colwise().maxCoeff() - g.M.colwise().minCoeff()).transpose(); }

TEST(ShoeLast, IsAbout270By100MillimetresAndScalesWithLength) {
  const SampledGrid g = sample_grid(ShoeLast({}), 161, 81);
  const Eigen::Vector3d e = extent(g);
  EXPECT_NEAR(e.x(), 270, 1e-9);        // the ends close at single points at x = 0 and x = L
  EXPECT_NEAR(e.y(), 100, 100 * 0.08);  // plus the inflare of the toe
  EXPECT_GT(e.z(), 60);
  EXPECT_LT(e.z(), 120);
  const Eigen::Vector3d e2 = extent(sample_grid(ShoeLast({135, 0.37, 0.075, 0.055}), 161, 81));
  EXPECT_NEAR(e2.x(), e.x() / 2, 1e-9);
  EXPECT_NEAR(e2.y(), e.y() / 2, 1e-9);
}

TEST(ShoeLast, SoleFacesDownAndTheSidesFaceMedialAndLateral) {
  const ShoeLast last({});
  const SampledGrid g = sample_grid(last, 41, 41);
  int sole = 0, interior = 0, exterior = 0;
  for (int i = 6; i < 35; ++i) {  // away from the rounded heel and toe
    for (int j = 0; j < g.nv; ++j) {
      const Eigen::Vector3d n = g.normal(i, j);
      switch (ShoeLast::region(g.v[j])) {
        case LastRegion::Sole:
          EXPECT_LT(n.z(), -0.3) << i << "," << j;
          ++sole;
          break;
        case LastRegion::Interior:
          EXPECT_GT(n.y(), -0.2) << i << "," << j;
          ++interior;
          break;
        case LastRegion::Exterior:
          EXPECT_LT(n.y(), 0.2) << i << "," << j;
          ++exterior;
          break;
      }
    }
  }
  EXPECT_GT(sole, 0);
  EXPECT_EQ(interior, exterior);
}

TEST(ShoeLast, HasToeSpringHeelLiftAndAHigherInstep) {
  const ShoeLast last({});
  const double tread = last.position(0.61, 0).z();
  // Where the sole is flat across (before it rounds up into the heel curve and the toe tip).
  EXPECT_NEAR(last.position(0.9, 0).z() - tread, 0.055 * 270, 1.0);
  EXPECT_NEAR(last.position(0.18, 0).z() - tread, 0.075 * 270, 1e-9);
  // The sole rounds up into the heel curve and the toe: the ends are single points on the rim.
  EXPECT_LT((last.position(0, -0.5) - last.position(0, 0.7)).norm(), 1e-9);
  EXPECT_LT((last.position(1, -0.5) - last.position(1, 0.7)).norm(), 1e-9);
  EXPECT_GT(last.position(0.02, 0).z(), last.position(0.18, 0).z() + 20);
  const double instep_top = last.position(0.35, 1).z(), toe_top = last.position(0.9, 1).z();
  EXPECT_GT(instep_top, toe_top + 20);
}

TEST(ShoeLast, IsC2AcrossThePiecewiseJoins) {
  const ShoeLast last({});
  for (double u0 : {0.18, 0.3, 0.58, 0.6, 0.62, 0.82, 0.88, 0.9}) {
    for (double v : {-0.8, 0.0, 0.5}) {
      const SurfaceDerivatives a = last.derivatives(u0 - 1e-9, v), b = last.derivatives(u0 + 1e-9, v);
      EXPECT_LT((a.x - b.x).norm(), 1e-5);
      EXPECT_LT((a.xu - b.xu).norm(), 1e-4);
      EXPECT_LT((a.xuu - b.xuu).norm(), 1e-3) << "u=" << u0;
    }
  }
}

TEST(ShoeLast, RegionsSplitTheCrossSectionIntoThreeBands) {
  EXPECT_EQ(ShoeLast::region(0), LastRegion::Sole);
  EXPECT_EQ(ShoeLast::region(-0.9), LastRegion::Interior);
  EXPECT_EQ(ShoeLast::region(0.9), LastRegion::Exterior);
  EXPECT_STREQ(to_string(LastRegion::Sole), "sole");
}

}  // namespace
}  // namespace unfurl
