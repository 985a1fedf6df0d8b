#include "cli/parse/memory_check.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.h"
#include "core/flatten/memory_estimate.h"

namespace unfurl::cli {
namespace {

TEST(MemoryCheck, RefusesWhatExceedsTheAvailableMemoryNamingBoth) {
  ::setenv("UNFURL_MEMORY_AVAILABLE", "4000000000", 1);
  EXPECT_EQ(available_memory_bytes(), 4000000000u);
  EXPECT_NO_THROW(require_memory(3000000000u, "x"));
  try {
    require_memory(estimate_sample_bytes(20000, 20000), "sample: cone on a 20000x20000 grid");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "sample: cone on a 20000x20000 grid: needs about 160.0 GB, more than the 4.0 GB available");
  }
  ::unsetenv("UNFURL_MEMORY_AVAILABLE");
  const auto real = available_memory_bytes();  // /proc/meminfo on Linux
  ASSERT_TRUE(real.has_value());
  EXPECT_GT(*real, 0u);
}

TEST(MemoryCheck, GigabytesWithOneDecimal) { EXPECT_EQ(format_gigabytes(24e9), "24.0 GB"); }

}  // namespace
}  // namespace unfurl::cli
