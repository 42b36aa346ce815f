#include "report/units_text.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace whirl {
namespace {

// The example machine of reports/paper.toml: g0 = 0.5 mm, ω_n = √1e5 rad/s, so Ω = 1 is 3,019.7 rpm and one g0 is
// 500 µm.
const PhysicalUnits machine{0.5e-3, 10.0, 2.0, std::sqrt(1e5)};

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
  const std::optional<PhysicalUnits> u = machine;
  EXPECT_EQ(speed_text(0.55, u, 2), "0.55 (1,661 rpm)");  // 0.55 × 3,019.7
  EXPECT_EQ(omega_text(0.475, u), "0.475 (1,434 rpm)");   // 0.475 × 3,019.7
  EXPECT_EQ(speed_interval_text(0.1, 0.42, u), "0.10 < Ω < 0.42 (302–1,268 rpm)");
  EXPECT_EQ(length_text(0.5, u, 2), "0.50 (250 µm)");                           // 0.5 × 500 µm
  EXPECT_EQ(time_text(25.581, u, 1), "25.6 (0.0809 s)");                        // 25.581 / 316.23 rad/s
  EXPECT_EQ(rate_band_text(0.02, 0.03, u), "0.02–0.03 (19,099–28,648 rpm/s)");  // × ω_n × 3,019.7
}

}  // namespace
}  // namespace whirl
