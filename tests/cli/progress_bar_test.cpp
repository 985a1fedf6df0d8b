#include "cli/progress_bar.h"

#include <gtest/gtest.h>

namespace unfurl::cli {
namespace {

TEST(ProgressBar, ShownOnlyOnATerminalWithoutQuiet) {
  EXPECT_TRUE(progress_wanted(true, false));
  EXPECT_FALSE(progress_wanted(true, true));
  EXPECT_FALSE(progress_wanted(false, false));
  EXPECT_FALSE(progress_wanted(false, true));
}

TEST(ProgressBar, LineShowsTheShareDoneAndTheTime) {
  EXPECT_EQ(format_progress_line("flatten arap", 0.5, 6.04, 10), "\rflatten arap [#####-----]  50%  6.0 s");
  EXPECT_EQ(format_progress_line("x", 0, 1, 4), "\rx [----]   0%  1.0 s");
  EXPECT_EQ(format_progress_line("x", 1.7, 2, 4), "\rx [####] 100%  2.0 s");  // clamped
  EXPECT_EQ(format_progress_line("x", -1, 2, 4), "\rx [----]   0%  2.0 s");
}

TEST(ProgressBar, DisabledBarStartsNoThreadAndHandsOutItsHook) {
  ProgressBar bar("x", false);
  bar.progress()->fraction = 0.5;
  EXPECT_EQ(bar.progress()->fraction.load(), 0.5);
  bar.finish();
}

}  // namespace
}  // namespace unfurl::cli
