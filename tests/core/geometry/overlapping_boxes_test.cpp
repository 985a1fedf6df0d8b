// The broad phase of the overlap checks (overlapping_boxes.h): the same pairs as testing every pair,
// touching boxes included, empty boxes never.
#include "core/geometry/overlapping_boxes.h"

#include <gtest/gtest.h>

#include <random>

namespace unfurl {
namespace {

std::vector<std::pair<int, int>> every_pair(const std::vector<Eigen::AlignedBox2d>& b) {
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < b.size(); ++i)
    for (size_t j = i + 1; j < b.size(); ++j)
      if (!b[i].isEmpty() && !b[j].isEmpty() && !b[i].intersection(b[j]).isEmpty())
        out.emplace_back(static_cast<int>(i), static_cast<int>(j));
  return out;
}

TEST(OverlappingBoxes, SameAsTestingEveryPair) {
  std::mt19937 rng(13);
  // Corners on a coarse lattice, so that many boxes share a side or a corner or an x start.
  std::uniform_int_distribution<int> corner(0, 40), size(0, 6);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::AlignedBox2d> boxes;
    for (int k = 0; k < 300; ++k) {
      const Eigen::Vector2d lo(corner(rng), corner(rng));
      boxes.emplace_back(lo, lo + Eigen::Vector2d(size(rng), size(rng)));
    }
    boxes[7] = Eigen::AlignedBox2d();  // empty: meets nothing
    EXPECT_EQ(overlapping_boxes(boxes), every_pair(boxes)) << "trial " << trial;
  }
}

TEST(OverlappingBoxes, TouchingBoxesMeetAndSeparatedOnesDoNot) {
  const std::vector<Eigen::AlignedBox2d> boxes = {
      {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)},
      {Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2)},            // the corner (1, 1) with 0
      {Eigen::Vector2d(1 + 1e-12, 0), Eigen::Vector2d(3, 0.5)},  // right of 0 by 1e-12, under 1
      {Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, -1)}};        // below all
  EXPECT_EQ(overlapping_boxes(boxes), (std::vector<std::pair<int, int>>{{0, 1}}));
}

}  // namespace
}  // namespace unfurl
