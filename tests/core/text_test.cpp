#include "crossplan/core/text.hpp"

#include <gtest/gtest.h>

#include "crossplan/core/error.hpp"

namespace crossplan::core {
namespace {

TEST(Text, StrictNumbers) {
  EXPECT_DOUBLE_EQ(parse_double("+2.5", "k"), 2.5);
  EXPECT_DOUBLE_EQ(parse_double(" -1e-2\t", "k"), -0.01);
  EXPECT_EQ(parse_int("12", "k"), 12);
  EXPECT_THROW(parse_int("12.0", "k"), Error);
  EXPECT_THROW(parse_double("1,5", "k"), Error);
  EXPECT_THROW(parse_double("inf", "k"), Error);
  EXPECT_THROW(parse_double("nan", "k"), Error);
  EXPECT_THROW(parse_double("+", "k"), Error);
  EXPECT_THROW(parse_uint64("", "k"), Error);
  EXPECT_THROW(parse_uint64("-1", "k"), Error);
  EXPECT_EQ(parse_uint64("18446744073709551615", "k"), 18446744073709551615ULL);
  EXPECT_THROW(parse_uint64("18446744073709551616", "k"), Error);  // out of range
}

TEST(Text, OptionalFormsRejectWithoutThrowing) {
  EXPECT_EQ(to_double("3.25"), 3.25);
  EXPECT_FALSE(to_double("3.25m").has_value());
  EXPECT_FALSE(to_double("").has_value());
  EXPECT_EQ(to_int(" -7 "), -7);
  EXPECT_FALSE(to_int("7.5").has_value());
}

TEST(Text, ErrorNamesWhatAndText) {
  try {
    parse_double("abc", "planner.dt_s");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("planner.dt_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'abc'"), std::string::npos) << e.what();
  }
}

TEST(Text, FormatDoubleRoundTripsExactly) {
  for (const double v : {0.1 + 0.2, 1e-300, -123456.789, 13.89}) {
    EXPECT_EQ(parse_double(format_double(v), "k"), v);
  }
}

TEST(Text, TrimRemovesBlanksOnly) {
  EXPECT_EQ(trim("  a b \r\n"), "a b");
  EXPECT_EQ(trim(" \t "), "");
}

}  // namespace
}  // namespace crossplan::core
