#include "core/io/first_occurrence_ids.h"

#include <gtest/gtest.h>

#include <vector>

namespace unfurl::detail {
namespace {

TEST(FirstOccurrenceIds, NumbersEqualItemsByTheirFirstOccurrence) {
  const std::vector<int> items = {30, 10, 30, 20, 10, 40, 20};
  int count = -1;
  const std::vector<int> ids = first_occurrence_ids(
      static_cast<int>(items.size()), [&](int a, int b) { return items[a] < items[b]; }, count);
  EXPECT_EQ(count, 4);
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 0, 2, 1, 3, 2}));
}

TEST(FirstOccurrenceIds, DistinctItemsKeepTheirOrderAndNoItemsGiveNoIds) {
  const std::vector<double> items = {0.5, -1.0, 2.0};
  int count = -1;
  EXPECT_EQ(first_occurrence_ids(
                3, [&](int a, int b) { return items[a] < items[b]; }, count),
            (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(count, 3);
  EXPECT_TRUE(first_occurrence_ids(
                  0, [](int, int) { return false; }, count)
                  .empty());
  EXPECT_EQ(count, 0);
}

}  // namespace
}  // namespace unfurl::detail
