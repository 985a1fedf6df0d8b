#include "core/io/field_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

TEST(FieldCsv, HeaderRowsAndNanAreWritten) {
  const std::string path = test::scratch_dir("field_csv") + "/fields.csv";
  Eigen::VectorXd a(3), b(3);
  a << 1, 2.5, NAN;
  b << -1, 0, 1e-3;
  write_fields_csv(path, "face", {"conformal", "area"}, {a, b});
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "face,conformal,area\n0,1,-1\n1,2.5,0\n2,nan,0.001\n");
}

TEST(FieldCsv, MismatchedColumnsAndUnwritablePathsAreErrors) {
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(3), b = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(write_fields_csv(test::scratch_dir("field_csv") + "/x.csv", "face", {"a", "b"}, {a, b}), InvalidInput);
  EXPECT_THROW(write_fields_csv(test::scratch_dir("field_csv") + "/x.csv", "face", {"a"}, {a, a}), InvalidInput);
  EXPECT_THROW(write_fields_csv("/nonexistent-dir/x.csv", "face", {"a"}, {a}), IoError);
}

}  // namespace
}  // namespace unfurl
