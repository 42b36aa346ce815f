// The report's number texts (report/units_text.cpp): three significant digits, including where rounding carries
// into the next decade, and the machine's units beside each quantity (with ω_n = 2π · 50 rad/s, Ω = 1 is
// 3,000 rpm; g0 = 0.5 mm; m = 10 kg, so a force of 1 is m ω_n² g0 = 493.5 N; τ = 1 is 1/ω_n = 3.18 ms).
#include "report/units_text.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace whirl {
namespace {

const std::optional<PhysicalUnits> machine = PhysicalUnits{0.5e-3, 10.0, 2.0, 2.0 * std::numbers::pi * 50.0};
const std::optional<PhysicalUnits> none;

TEST(UnitsText, ThreeSignificantDigits) {
  EXPECT_EQ(three_digits(0.0123), "0.0123");
  EXPECT_EQ(three_digits(1.234), "1.23");
  EXPECT_EQ(three_digits(123.4), "123");
  EXPECT_EQ(three_digits(-0.04567), "-0.0457");
  EXPECT_EQ(three_digits(0.0), "0");
  EXPECT_EQ(three_digits(12345.0), "12,345");  // whole numbers from 1,000 on
  EXPECT_EQ(three_digits(std::numeric_limits<double>::infinity()), "∞");
  EXPECT_EQ(three_digits(-std::numeric_limits<double>::infinity()), "—");
  EXPECT_EQ(three_digits(std::numeric_limits<double>::quiet_NaN()), "—");
}

// Where rounding to three digits reaches the next power of ten, the text still has three digits.
TEST(UnitsText, RoundingIntoTheNextDecadeKeepsThreeDigits) {
  EXPECT_EQ(three_digits(9.994), "9.99");  // just below: no carry
  EXPECT_EQ(three_digits(9.996), "10.0");
  EXPECT_EQ(three_digits(99.96), "100");
  EXPECT_EQ(three_digits(0.09996), "0.100");
  EXPECT_EQ(three_digits(-9.996), "-10.0");
  EXPECT_EQ(three_digits(999.4), "999");
  EXPECT_EQ(three_digits(999.6), "1,000");
  EXPECT_EQ(three_digits(1000.0), "1,000");
}

TEST(UnitsText, EachQuantityCarriesTheMachinesUnitBesideIt) {
  EXPECT_EQ(speed_text(0.564, none), "0.564");
  EXPECT_EQ(speed_text(0.564, machine), "0.564 (1,692 rpm)");
  EXPECT_EQ(speed_text(0.5, machine, 2), "0.50 (1,500 rpm)");
  EXPECT_EQ(speed_band_text(0.73, 1.51, machine), "0.73–1.51 (2,190–4,530 rpm)");
  EXPECT_EQ(speed_band_text(0.731, 0.733, machine), "0.73 (2,193 rpm)");  // both ends print 0.73: one speed
  EXPECT_EQ(speed_band_text(0.73, 1.51, none), "0.73–1.51");
  // 0.001 · ω_n · 3,000 rpm = 942 rpm/s.
  EXPECT_EQ(rate_text(0.001, machine), "0.001 (942 rpm/s)");
  EXPECT_EQ(rate_text(0.001, none), "0.001");
  EXPECT_EQ(length_text(0.98, machine), "0.980 (490 µm)");
  EXPECT_EQ(force_text(0.047, machine), "0.0470 (23.2 N)");
  EXPECT_EQ(time_text(120.0, machine), "120 (0.382 s)");
  EXPECT_EQ(time_text(120.0, none), "120");
}

// The example machine of reports/paper.toml: g0 = 0.5 mm, ω_n = √1e5 rad/s, so Ω = 1 is 3,019.7 rpm and one g0 is
// 500 µm.
const PhysicalUnits example_machine{0.5e-3, 10.0, 2.0, std::sqrt(1e5)};

TEST(UnitsText, WithoutUnitsEveryTextIsTheNondimensionalOneAlone) {
  EXPECT_EQ(speed_text(0.55, std::nullopt, 2), "0.55");
  EXPECT_EQ(omega_text(0.475, std::nullopt), "0.475");
  EXPECT_EQ(speed_band_text(0.73, 0.731, std::nullopt), "0.73");  // both ends print the same: one speed
  EXPECT_EQ(speed_interval_text(0.1, 0.42, std::nullopt), "0.10 < Ω < 0.42");
  EXPECT_EQ(length_text(0.5, std::nullopt, 2), "0.50");
  EXPECT_EQ(length_text(0.98, std::nullopt), "0.980");
  EXPECT_EQ(time_text(25.581, std::nullopt, 1), "25.6");
  EXPECT_EQ(rate_band_text(0.02, 0.03, std::nullopt), "0.02–0.03");
}

TEST(UnitsText, WithUnitsThePhysicalValueFollowsInBrackets) {
  const std::optional<PhysicalUnits> u = example_machine;
  EXPECT_EQ(speed_text(0.55, u, 2), "0.55 (1,661 rpm)");  // 0.55 × 3,019.7
  EXPECT_EQ(omega_text(0.475, u), "0.475 (1,434 rpm)");   // 0.475 × 3,019.7
  EXPECT_EQ(speed_interval_text(0.1, 0.42, u), "0.10 < Ω < 0.42 (302–1,268 rpm)");
  EXPECT_EQ(length_text(0.5, u, 2), "0.50 (250 µm)");                           // 0.5 × 500 µm
  EXPECT_EQ(time_text(25.581, u, 1), "25.6 (0.0809 s)");                        // 25.581 / 316.23 rad/s
  EXPECT_EQ(rate_band_text(0.02, 0.03, u), "0.02–0.03 (19,099–28,648 rpm/s)");  // × ω_n × 3,019.7
}

}  // namespace
}  // namespace whirl
