// The pattern's check of its cut lines (overlapping_regions.h): the same pairs as intersecting every
// pair with Clipper, among regions whose boxes overlap while the polygons do not, that share an edge
// (no area in common), and that overlap by a sliver.
#include "core/pattern/overlapping_regions.h"

#include <gtest/gtest.h>

#include <random>

#include "core/pattern/clipper_paths.h"

namespace unfurl {
namespace {

MatrixX2d triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  MatrixX2d P(3, 2);
  P << a.transpose(), b.transpose(), c.transpose();
  return P;
}

std::vector<std::pair<int, int>> every_pair(const std::vector<std::vector<MatrixX2d>>& r) {
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < r.size(); ++i)
    for (size_t j = i + 1; j < r.size(); ++j)
      if (intersection_area(r[i], r[j]) > 1e-6) out.emplace_back(static_cast<int>(i), static_cast<int>(j));
  return out;
}

TEST(OverlappingRegions, SameAsIntersectingEveryPair) {
  std::mt19937 rng(29);
  // Right triangles with corners on a 1 mm lattice: the two halves of a lattice square share their
  // diagonal and overlap in their boxes only; neighbours share edges; others overlap.
  std::uniform_int_distribution<int> corner(0, 30), size(1, 4), half(0, 1);
  std::vector<std::vector<MatrixX2d>> regions;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d lo(corner(rng), corner(rng));
    const double s = size(rng);
    const Eigen::Vector2d x(s, 0), y(0, s);
    regions.push_back({half(rng) ? triangle(lo, lo + x, lo + x + y) : triangle(lo, lo + x + y, lo + y)});
  }
  regions.push_back({});  // a piece without cut line: overlaps nothing
  regions.push_back({triangle({100, 100}, {101, 100}, {101, 101}), triangle({100, 100}, {101, 101}, {100, 101})});
  regions.push_back({triangle({100.9, 100.5}, {102, 100.5}, {102, 101})});  // a sliver (2e-3 mm^2) into the square
  const std::vector<std::pair<int, int>> pairs = overlapping_regions(regions);
  EXPECT_EQ(pairs, every_pair(regions));
  EXPECT_FALSE(pairs.empty());
  EXPECT_EQ(pairs.back(), std::make_pair(401, 402));
}

}  // namespace
}  // namespace unfurl
