#include "cli/parse/did_you_mean.h"

#include <gtest/gtest.h>

#include "cli/parse/usage_error.h"

namespace unfurl::cli {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0);
  EXPECT_EQ(edit_distance("cone", "cone"), 0);
  EXPECT_EQ(edit_distance("con", "cone"), 1);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("", "abc"), 3);
}

TEST(DidYouMean, SuggestsNearNamesOnly) {
  const std::vector<std::string> surfaces = {"cylinder", "cone", "hemisphere", "sphere", "torus"};
  EXPECT_EQ(did_you_mean("con", surfaces), " (did you mean cone?)");
  EXPECT_EQ(did_you_mean("hemisfere", surfaces), " (did you mean hemisphere?)");
  EXPECT_EQ(did_you_mean("hemi", surfaces), " (did you mean hemisphere?)");  // a prefix
  EXPECT_EQ(did_you_mean("teapot", surfaces), "");
  EXPECT_EQ(did_you_mean("", surfaces), "");
  EXPECT_EQ(closest_name("--ouf", {"--out", "--grid"}), "--out");
}

TEST(RequireKnown, NamesTheFlagTheSuggestionAndTheList) {
  EXPECT_NO_THROW(require_known("--method", "method", "lscm", {"lscm", "arap"}));
  try {
    require_known("--method", "method", "arpa", {"lscm", "arap"});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--method: unknown method 'arpa' (did you mean arap?; methods: lscm, arap)");
  }
}

}  // namespace
}  // namespace unfurl::cli
