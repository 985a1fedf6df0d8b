#include "cli/parse/values.h"

#include <gtest/gtest.h>

#include "cli/parse/usage_error.h"

namespace unfurl::cli {
namespace {

TEST(ParseNumber, TakesDecimalsAndRefusesHexNanInfAndJunk) {
  EXPECT_EQ(parse_number("16", "--x"), 16);
  EXPECT_EQ(parse_number("-1.5e2", "--x"), -150);
  EXPECT_EQ(parse_number("+4", "--x"), 4);
  for (const char* t : {"0x10", "0X10", "nan", "inf", "-inf", "infinity", "1e999", "", " 1", "1 ", "1,5", "1.2.3"})
    EXPECT_THROW(parse_number(t, "--x"), UsageError) << t;
  try {
    parse_number("0x10", "--param radius");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "--param radius: '0x10' is not a finite number");
  }
}

TEST(ParseLengthUnit, FourUnitsExactlyAndADidYouMeanOtherwise) {
  EXPECT_EQ(parse_length_unit("mm"), LengthUnit::mm);
  EXPECT_EQ(parse_length_unit("cm"), LengthUnit::cm);
  EXPECT_EQ(parse_length_unit("m"), LengthUnit::m);
  EXPECT_EQ(parse_length_unit("in", "--x"), LengthUnit::in);
  auto message = [](const std::string& t) {
    try {
      parse_length_unit(t);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("MM"), "--units: unknown unit 'MM' (did you mean mm?; units: mm, cm, m, in)");
  EXPECT_EQ(message("inch"), "--units: unknown unit 'inch' (did you mean in?; units: mm, cm, m, in)");
  EXPECT_EQ(message("furlong"), "--units: unknown unit 'furlong' (units: mm, cm, m, in)");
  EXPECT_EQ(message(""), "--units: unknown unit '' (units: mm, cm, m, in)");
}

TEST(ParseInteger, RangeAndDigitsOnly) {
  EXPECT_EQ(parse_integer("12", "--n", 0, 20), 12);
  for (const char* t : {"21", "-1", "2.5", "0x3", "1e1", "", "99999999999999999999"})
    EXPECT_THROW(parse_integer(t, "--n", 0, 20), UsageError) << t;
}

TEST(ParseGrid, SidesFromTwoTo20000) {
  EXPECT_EQ(parse_grid("33x17"), std::make_pair(33, 17));
  EXPECT_EQ(parse_grid("2X20000"), std::make_pair(2, 20000));
  for (const char* t : {"1x5", "5x20001", "abc", "5", "5x", "x5", "5x5x5", "+5x5", "0x10"})
    EXPECT_THROW(parse_grid(t), UsageError) << t;
}

TEST(ParseParams, NamesOnceAndFiniteDecimalValues) {
  const auto p = parse_params({"radius=3", "height=2.5"});
  EXPECT_EQ(p.at("radius"), 3);
  EXPECT_EQ(p.at("height"), 2.5);
  EXPECT_THROW(parse_params({"radius=0x10"}), UsageError);
  EXPECT_THROW(parse_params({"radius=nan"}), UsageError);
  EXPECT_THROW(parse_params({"radius"}), UsageError);
  EXPECT_THROW(parse_params({"=3"}), UsageError);
  EXPECT_THROW(parse_params({"radius=1", "radius=2"}), UsageError);
}

TEST(ParseCurve, CurvesRangesAndAuto) {
  InitialCurve c;
  EXPECT_TRUE(parse_curve("v=5:10-40", c));
  EXPECT_EQ(c.index, 5);
  EXPECT_EQ(c.from, 10);
  EXPECT_EQ(c.to, 40);
  EXPECT_FALSE(parse_curve("auto", c));
  EXPECT_THROW(parse_curve("x=3", c), UsageError);
  EXPECT_THROW(parse_curve("u=3:9", c), UsageError);
}

}  // namespace
}  // namespace unfurl::cli
