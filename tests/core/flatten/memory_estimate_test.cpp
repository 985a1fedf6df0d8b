#include "core/flatten/memory_estimate.h"

#include <gtest/gtest.h>

namespace unfurl {
namespace {

TEST(MemoryEstimate, GrowsWithTheGridAndTheSolver) {
  EXPECT_LT(estimate_sample_bytes(100, 100), estimate_sample_bytes(1000, 1000));
  // Measured peaks (the calibration in memory_estimate.h): 1000x1000 sampled and written ~0.45 GB.
  EXPECT_NEAR(static_cast<double>(estimate_sample_bytes(1000, 1000)), 0.45e9, 0.1e9);
  EXPECT_GT(estimate_flatten_bytes(90000, find_method("arap")), estimate_flatten_bytes(90000, find_method("catmull")));
}

}  // namespace
}  // namespace unfurl
