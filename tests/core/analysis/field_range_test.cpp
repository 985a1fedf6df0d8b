#include "core/analysis/field_range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"

namespace unfurl {
namespace {

const Eigen::VectorXd kEqual;  // no weights: every value counts 1

// 0, 1, ..., 99 followed by `outliers` values of 1e6.
Eigen::VectorXd ramp_with_outliers(int outliers) {
  Eigen::VectorXd v(100 + outliers);
  for (int i = 0; i < 100; ++i) v[i] = i;
  for (int i = 0; i < outliers; ++i) v[100 + i] = 1e6;
  return v;
}

TEST(RobustRange, ExcludesOutliersAndReportsTheClippedShare) {
  const FieldRange r = robust_range(ramp_with_outliers(2), kEqual);  // 2 of 102 values are outliers
  // Quartiles 25 and 76 (the values reaching 25% and 75% of the count), IQR 51: the upper fence is
  // 76 + 1.5 * 51 = 152.5; the lower one, -51.5, lies below the values, so the range starts at 0.
  EXPECT_DOUBLE_EQ(r.max, 152.5);
  EXPECT_DOUBLE_EQ(r.min, 0.0);
  EXPECT_DOUBLE_EQ(r.above, 2.0 / 102.0);
  EXPECT_DOUBLE_EQ(r.below, 0.0);
}

TEST(RobustRange, KeepsTheWholeRangeOfASmoothField) {
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(1000, -3.0, 5.0);
  v[10] = std::numeric_limits<double>::quiet_NaN();
  v[20] = std::numeric_limits<double>::infinity();
  const FieldRange r = robust_range(v, kEqual);
  EXPECT_DOUBLE_EQ(r.min, -3.0);
  EXPECT_DOUBLE_EQ(r.max, 5.0);
  EXPECT_EQ(r.below, 0.0);
  EXPECT_EQ(r.above, 0.0);
}

TEST(RobustRange, WeighsValuesByTheirShareOfTheSurface) {
  Eigen::VectorXd v = ramp_with_outliers(1), w = Eigen::VectorXd::Ones(101);
  w[100] = 1e-3;  // a sliver triangle: an outlier, clipped, and a tiny share of the surface
  FieldRange r = robust_range(v, w);
  EXPECT_DOUBLE_EQ(r.max, 150.0);  // quartiles 25 and 75 of the weight
  EXPECT_NEAR(r.above, 1e-3 / 100.001, 1e-15);
  w[100] = 1e3;  // the same value on most of the surface is the field, not an outlier
  r = robust_range(v, w);
  EXPECT_DOUBLE_EQ(r.max, 1e6);
  EXPECT_EQ(r.above, 0.0);
}

TEST(RobustRange, SignedFieldsGetASymmetricRangeWithoutTheirOutliers) {
  Eigen::VectorXd v(200);
  for (int i = 0; i < 200; ++i) v[i] = (i % 2 ? 1.0 : -1.0) * 1e-4 * (i / 2);  // |v|: 0, then 1e-4 .. 99e-4 twice
  v[0] = -5.0;                                                                 // one spike
  RangeRule rule;
  rule.symmetric = true;
  const FieldRange r = robust_range(v, kEqual, rule);
  // Quartiles of |v|: 25e-4 and 75e-4; upper fence 75e-4 + 1.5 * 50e-4.
  EXPECT_NEAR(r.max, 75e-4 + 1.5 * 50e-4, 1e-15);
  EXPECT_DOUBLE_EQ(r.min, -r.max);
  EXPECT_DOUBLE_EQ(r.below, 1.0 / 200.0);  // the spike
  EXPECT_EQ(r.above, 0.0);
}

TEST(RobustRange, PhysicalMinimumStartsTheRange) {
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(100, 1.2, 1.5);
  v[0] = 1.0 - 1e-15;  // rounding below the bound is not clipping
  v[99] = 80.0;        // a pole
  RangeRule rule;
  rule.lower_bound = 1.0;
  const FieldRange r = robust_range(v, kEqual, rule);
  EXPECT_DOUBLE_EQ(r.min, 1.0);
  EXPECT_GT(r.max, 1.5);
  EXPECT_LT(r.max, 2.0);
  EXPECT_EQ(r.below, 0.0);
  EXPECT_DOUBLE_EQ(r.above, 0.01);
}

TEST(RobustRange, AFieldConstantButForAFewValuesShowsThemAll) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(100);  // developable but for two vertices
  v[3] = 2e-3;
  v[7] = -1e-3;
  RangeRule rule;
  rule.symmetric = true;
  const FieldRange r = robust_range(v, kEqual, rule);
  EXPECT_DOUBLE_EQ(r.max, 2e-3);
  EXPECT_DOUBLE_EQ(r.min, -2e-3);
  EXPECT_EQ(r.above + r.below, 0.0);
}

TEST(RobustRange, ConstantEmptyAndBadInput) {
  EXPECT_DOUBLE_EQ(robust_range(Eigen::VectorXd::Constant(5, 2.0), kEqual).min, 1.5);
  EXPECT_DOUBLE_EQ(robust_range(Eigen::VectorXd::Constant(5, 2.0), kEqual).max, 2.5);
  RangeRule symmetric;
  symmetric.symmetric = true;
  EXPECT_DOUBLE_EQ(robust_range(Eigen::VectorXd::Zero(5), kEqual, symmetric).max, 1.0);
  const FieldRange none = robust_range(Eigen::VectorXd::Constant(3, std::nan("")), kEqual);
  EXPECT_DOUBLE_EQ(none.min, 0.0);
  EXPECT_DOUBLE_EQ(none.max, 1.0);
  RangeRule bad;
  bad.fence = -1;
  EXPECT_THROW(robust_range(Eigen::VectorXd::Zero(3), kEqual, bad), InvalidInput);
  EXPECT_THROW(robust_range(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(2)), InvalidInput);
}

TEST(RobustRange, CategoricalFieldsAreNeverClipped) {
  const RangeRule rule = default_range_rule(find_field("piece"));
  EXPECT_TRUE(std::isinf(rule.fence));
  const FieldRange r = robust_range(ramp_with_outliers(1), kEqual, rule);
  EXPECT_DOUBLE_EQ(r.max, 1e6);
  EXPECT_EQ(r.above, 0.0);
  EXPECT_TRUE(default_range_rule(find_field("gauss")).symmetric);
  EXPECT_EQ(default_range_rule(find_field("conformal")).lower_bound, 1.0);
  EXPECT_EQ(find_field("point_class").classes.size(), 3u);
}

TEST(FieldWeights, AreTriangleAreasAndAThirdOfThemPerVertex) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 3;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;  // areas 2 and 3
  const Eigen::VectorXd f = field_weights(m, FieldLocation::face), v = field_weights(m, FieldLocation::vertex);
  EXPECT_DOUBLE_EQ(f[0], 2.0);
  EXPECT_DOUBLE_EQ(f[1], 3.0);
  EXPECT_DOUBLE_EQ(v[0], 5.0 / 3.0);
  EXPECT_DOUBLE_EQ(v[1], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(v.sum(), 5.0);
}

TEST(ClipShares, CountsTheShareOutsideAChosenRange) {
  const FieldRange r = clip_shares(Eigen::VectorXd::LinSpaced(10, 0.0, 9.0), kEqual, 2.0, 6.0);
  EXPECT_DOUBLE_EQ(r.below, 0.2);
  EXPECT_DOUBLE_EQ(r.above, 0.3);
}

}  // namespace
}  // namespace unfurl
