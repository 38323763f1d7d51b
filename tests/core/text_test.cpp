#include "crossplan/core/text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/support/thrown_message.hpp"
#include "crossplan/core/error.hpp"

namespace crossplan::core {
namespace {

using test_support::thrown_message;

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

TEST(Text, BoundedNumbersNameTheSettingAndTheRange) {
  EXPECT_DOUBLE_EQ(parse_double("10", "k", 0.0, 10.0), 10.0);
  EXPECT_DOUBLE_EQ(parse_double("0", "k", 0.0, 10.0), 0.0);
  const std::string big = thrown_message([] { parse_double("1e9", "planner.dt_s", 0.001, 10.0); });
  EXPECT_NE(big.find("planner.dt_s"), std::string::npos) << big;
  EXPECT_NE(big.find("[0.001, 10]"), std::string::npos) << big;
  EXPECT_NE(big.find("1e9"), std::string::npos) << big;
  EXPECT_THROW(parse_double("inf", "k", 0.0, 1e300), Error);
  EXPECT_EQ(parse_int("7", "k", 1, 7), 7);
  EXPECT_THROW(parse_int("8", "k", 1, 7), Error);
  const std::string huge =
      thrown_message([] { parse_int("2147483648", "planner.particles", 1, 9); });
  EXPECT_NE(huge.find("must be in [1, 9]"), std::string::npos) << huge;
  EXPECT_NE(thrown_message([] { parse_int("1.5", "k", 1, 9); }).find("not an integer"),
            std::string::npos);
  const std::string negative = thrown_message([] { parse_uint64("-1", "--seed", 0, 2147483647); });
  EXPECT_NE(negative.find("--seed"), std::string::npos) << negative;
  EXPECT_NE(negative.find("'-1' is not in [0, 2147483647]"), std::string::npos) << negative;
  EXPECT_EQ(negative.find("18446744073709551615"), std::string::npos) << negative;
  EXPECT_THROW(parse_uint64("2147483648", "--seed", 0, 2147483647), Error);
  EXPECT_EQ(parse_uint64("2147483647", "--seed", 0, 2147483647), 2147483647u);
}

TEST(Text, CheckRangeRejectsNan) {
  EXPECT_NO_THROW(check_range(5.0, "k", 0.0, 5.0));
  EXPECT_THROW(check_range(std::nan(""), "k", 0.0, 5.0), Error);
  EXPECT_NE(thrown_message([] {
              check_range(120.0, "model.ego_length_m", 1.0, 25.0);
            }).find("model.ego_length_m: must be in [1, 25], got 120"),
            std::string::npos);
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

TEST(Text, ValidUtf8) {
  EXPECT_TRUE(is_valid_utf8(""));
  EXPECT_TRUE(is_valid_utf8("plain/ascii.sumocfg"));
  EXPECT_TRUE(is_valid_utf8("Δt \xe2\x82\xac \xf0\x9f\x9a\x97"));  // 2-, 3- and 4-byte forms
  EXPECT_FALSE(is_valid_utf8("bad\xffname"));
  EXPECT_FALSE(is_valid_utf8("\xfe"));
  EXPECT_FALSE(is_valid_utf8("\x80"));              // stray continuation byte
  EXPECT_FALSE(is_valid_utf8("\xc3"));              // truncated
  EXPECT_FALSE(is_valid_utf8("\xe2\x82"));          // truncated
  EXPECT_FALSE(is_valid_utf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xed\xa0\x80"));      // surrogate U+D800
  EXPECT_FALSE(is_valid_utf8("\xf4\x90\x80\x80"));  // above U+10FFFF
}

}  // namespace
}  // namespace crossplan::core
