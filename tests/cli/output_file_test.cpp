#include "cli/parse/output_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/parse/usage_error.h"
#include "core/error.h"

namespace unfurl::cli {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(UNFURL_BINARY_DIR) / "test_scratch" / "output_file" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t files_in(const fs::path& d) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

TEST(OutputSet, ExtensionsFollowTheWriter) {
  const fs::path d = scratch("ext");
  OutputSet o;
  EXPECT_THROW(o.declare("--out", (d / "x.jpg").string(), OutputKind::png), UsageError);
  EXPECT_THROW(o.declare("--out", (d / "x.xyz").string(), OutputKind::mesh), UsageError);
  EXPECT_THROW(o.declare("--report", (d / "x.obj").string(), OutputKind::json), UsageError);
  EXPECT_NO_THROW(o.declare("--out", (d / "x.GLB").string(), OutputKind::mesh));
  EXPECT_NO_THROW(o.declare("--report", "-", OutputKind::json));
  EXPECT_TRUE(o.uses_stdout());
}

TEST(OutputSet, RefusesTheSameFileTwiceHoweverSpelt) {
  const fs::path d = scratch("dup");
  OutputSet o;
  o.declare("--out", (d / "a.json").string(), OutputKind::json);
  EXPECT_THROW(o.declare("--report", (d / "." / "a.json").string(), OutputKind::json), UsageError);
  o.declare("--out2", "-", OutputKind::json);
  EXPECT_THROW(o.declare("--report", "-", OutputKind::json), UsageError);
  EXPECT_THROW(o.declare("--out", (d / "none" / "a.json").string(), OutputKind::json), IoError);
}

TEST(OutputSet, NothingIsReplacedUntilCommit) {
  const fs::path d = scratch("commit");
  const std::string a = (d / "a.json").string();
  std::ofstream(a) << "good";
  {
    OutputSet o;
    o.declare("--out", a, OutputKind::json);
    o.write(a, "new");
    EXPECT_EQ(slurp(a), "good");
    EXPECT_EQ(files_in(d), 2u);  // a.json and its temporary
  }  // not committed: the temporary goes, the good file stays
  EXPECT_EQ(slurp(a), "good");
  EXPECT_EQ(files_in(d), 1u);
  OutputSet o;
  o.declare("--out", a, OutputKind::json);
  o.write(a, "new");
  o.commit();
  EXPECT_EQ(slurp(a), "new");
  EXPECT_EQ(files_in(d), 1u);
}

TEST(OutputSet, SpecialFilesAreWrittenInPlaceAndTheirErrorsReported) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  OutputSet o;
  o.declare("--out", "/dev/full", OutputKind::mesh);  // a device needs no extension
  o.write("/dev/full", std::string(1 << 16, 'x'));
  EXPECT_THROW(o.commit(), IoError);
}

}  // namespace
}  // namespace unfurl::cli
