// The flat signed areas (cross2.h): their sign is the orientation, their size twice the area.
#include "core/geometry/cross2.h"

#include <gtest/gtest.h>

namespace unfurl {
namespace {

TEST(Cross2, IsTwiceTheSignedAreaCounterClockwisePositive) {
  const Eigen::Vector2d p(1, 1), q(4, 1), r(1, 3);  // a right triangle of legs 3 and 2: area 3
  EXPECT_DOUBLE_EQ(orient2(p, q, r), 6);
  EXPECT_DOUBLE_EQ(orient2(p, r, q), -6);
  EXPECT_DOUBLE_EQ(orient2(q, r, p), 6);  // a cyclic shift keeps the orientation
  EXPECT_DOUBLE_EQ(cross2(q - p, r - p), 6);
  EXPECT_DOUBLE_EQ(cross2(Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)), 1);
  EXPECT_DOUBLE_EQ(orient2(p, Eigen::Vector2d(2, 2), Eigen::Vector2d(5, 5)), 0);  // collinear
}

}  // namespace
}  // namespace unfurl
