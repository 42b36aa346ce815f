#include "base/number_text.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <string>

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

TEST(NumberText, TrimmedFixedDropsTrailingZerosAndTheNegativeZero) {
  EXPECT_EQ(trimmed_fixed(1.25, 3), "1.25");
  EXPECT_EQ(trimmed_fixed(2.0004, 3), "2");
  EXPECT_EQ(trimmed_fixed(100.0, 3), "100");
  EXPECT_EQ(trimmed_fixed(100.0, 0), "100");  // no point: the zeros are digits
  EXPECT_EQ(trimmed_fixed(-0.0001, 3), "0");
  EXPECT_EQ(trimmed_fixed(-12.3456, 3), "-12.346");
}

// The CSV tables' numbers and the figures' data files: what printf's %.10g and %.17g write, digit for digit.
TEST(NumberText, SignificantTextWritesWhatPrintfWrites) {
  EXPECT_EQ(significant_text(1234567.891, 4), "1.235e+06");
  EXPECT_EQ(csv_number(0.5), "0.5");
  EXPECT_EQ(csv_number(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(csv_number(-2.5e-7), "-2.5e-07");
  EXPECT_EQ(csv_number(12345678901.0), "1.23456789e+10");
  EXPECT_EQ(full_precision_text(0.1), "0.10000000000000001");
  EXPECT_EQ(full_precision_text(3.0), "3");
  EXPECT_EQ(csv_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(csv_number(-std::numeric_limits<double>::infinity()), "-inf");
  for (const double v : {0.0, 1e-300, 6.02214076e23, -0.7071067811865476, 1.7976931348623157e308, 123.456, 1e16}) {
    for (const int digits : {3, 10, 12, 17}) {
      char expected[64];
      std::snprintf(expected, sizeof expected, "%.*g", digits, v);
      EXPECT_EQ(significant_text(v, digits), expected) << v << " at " << digits << " digits";
    }
  }
  std::string row = "x=";
  append_csv_number(row, 0.25);
  EXPECT_EQ(row, "x=0.25");
}

}  // namespace
}  // namespace whirl
