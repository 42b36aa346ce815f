#include "base/number_text.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace whirl {
namespace {

TEST(NumberText, FixedRoundsToTheGivenDecimals) {
  EXPECT_EQ(fixed(0.425, 4), "0.4250");
  EXPECT_EQ(fixed(0.4256, 3), "0.426");
  EXPECT_EQ(fixed(2.5, 0), "2");  // printf rounds half to even
  EXPECT_EQ(fixed(-1.0 / 3.0, 2), "-0.33");
  EXPECT_EQ(fixed(63.0, 1), "63.0");
}

TEST(NumberText, SignedFixedAlwaysShowsTheSign) {
  EXPECT_EQ(signed_fixed(0.005, 4), "+0.0050");
  EXPECT_EQ(signed_fixed(-0.0123, 3), "-0.012");
  EXPECT_EQ(signed_fixed(0.0, 1), "+0.0");
  EXPECT_EQ(signed_fixed(37.5, 1), "+37.5");
  EXPECT_EQ(signed_fixed(-0.0002, 3), "-0.000");  // the sign of what was rounded away stays
}

TEST(NumberText, DecimalTextIsTheShortestPlainDecimal) {
  EXPECT_EQ(decimal_text(0.55), "0.55");
  EXPECT_EQ(decimal_text(0.475), "0.475");
  EXPECT_EQ(decimal_text(1.0), "1");
  EXPECT_EQ(decimal_text(250.0), "250");
  EXPECT_EQ(decimal_text(0.1 + 0.2), "0.3");  // 0.30000000000000004 is within 1e-9 of 0.3
  EXPECT_EQ(decimal_text(-0.0), "0");
  EXPECT_EQ(decimal_text(-0.25), "-0.25");
  EXPECT_EQ(decimal_text(1.25e-6), "0.00000125");     // no exponent
  EXPECT_EQ(decimal_text(1.0 / 3.0), "0.333333333");  // 9 decimals are within 1e-9
}

TEST(NumberText, RoundTripTextReadsBackExactly) {
  EXPECT_EQ(round_trip_text(0.1), "0.1");
  EXPECT_EQ(round_trip_text(3.0), "3");
  EXPECT_EQ(round_trip_text(1e-5), "1e-05");
  EXPECT_EQ(round_trip_text(0.1 + 0.2), "0.30000000000000004");  // exact, unlike decimal_text
  EXPECT_EQ(round_trip_text(-2.5), "-2.5");
  EXPECT_EQ(round_trip_text(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(round_trip_text(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(round_trip_text(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumberText, DigitGroupsSeparateThousands) {
  EXPECT_EQ(digit_groups(0), "0");
  EXPECT_EQ(digit_groups(999), "999");
  EXPECT_EQ(digit_groups(1000), "1,000");
  EXPECT_EQ(digit_groups(1442334), "1,442,334");
  EXPECT_EQ(digit_groups(223104), "223,104");
  EXPECT_EQ(digit_groups(-1234), "-1,234");
  EXPECT_EQ(digit_groups(-123), "-123");
}

TEST(NumberText, ByteSizeTextPicksTheUnit) {
  EXPECT_EQ(byte_size_text(0), "0 B");
  EXPECT_EQ(byte_size_text(1023), "1023 B");
  EXPECT_EQ(byte_size_text(1024), "1 kB");
  EXPECT_EQ(byte_size_text(12 * 1024 + 100), "12 kB");
  EXPECT_EQ(byte_size_text(1024 * 1024 - 1), "1024 kB");  // still below 1 MB: whole kB, rounded
  EXPECT_EQ(byte_size_text(1024 * 1024), "1.0 MB");
  EXPECT_EQ(byte_size_text(3565158), "3.4 MB");  // 3.4 × 1024²
}

}  // namespace
}  // namespace whirl
