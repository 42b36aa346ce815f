#include "figure/ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace whirl {
namespace {

bool is_nice_step(double step) {
  double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (std::fabs(mantissa - m) < 1e-9) return true;
  return false;
}

TEST(Ticks, NiceNumberRoundsToOneTwoFive) {
  EXPECT_DOUBLE_EQ(nice_number(0.13, true), 0.1);
  EXPECT_DOUBLE_EQ(nice_number(0.26, true), 0.2);
  EXPECT_DOUBLE_EQ(nice_number(0.4, true), 0.5);
  EXPECT_DOUBLE_EQ(nice_number(8, true), 10);
  EXPECT_DOUBLE_EQ(nice_number(0.13, false), 0.2);
  EXPECT_DOUBLE_EQ(nice_number(3, false), 5);
  EXPECT_DOUBLE_EQ(nice_number(1, false), 1);
}

TEST(Ticks, StepsAreNiceAndTicksInsideTheRange) {
  for (auto [lo, hi] : {std::pair{0.2, 1.8}, {-0.57, 0.61}, {-105.0, 3.0}, {0.0, 2.75}, {1234.0, 1299.0}}) {
    for (int n = 2; n <= 11; ++n) {
      auto ticks = nice_ticks(lo, hi, n);
      ASSERT_GE(ticks.size(), 1u);
      EXPECT_LE(static_cast<int>(ticks.size()), n);
      for (const auto& t : ticks) {
        EXPECT_GE(t.value, lo - 1e-9);
        EXPECT_LE(t.value, hi + 1e-9);
      }
      if (ticks.size() >= 2) {
        EXPECT_TRUE(is_nice_step(ticks[1].value - ticks[0].value)) << lo << " " << hi << " " << n;
      }
    }
  }
}

TEST(Ticks, LabelsUseTheStepsDecimalsAndATrueMinus) {
  auto ticks = nice_ticks(-0.5, 0.5, 5);
  ASSERT_EQ(ticks.size(), 5u);
  EXPECT_EQ(ticks[0].label, "\u22120.4");
  EXPECT_EQ(ticks[2].label, "0.0");
  EXPECT_EQ(ticks[4].label, "0.4");
  EXPECT_EQ(nice_ticks(0, 100, 3)[1].label, "50");
  EXPECT_EQ(format_tick(-0.0, 0), "0");
  EXPECT_EQ(format_tick(-1e-12, 1), "0.0");
}

TEST(Ticks, LogAxisGetsDecades) {
  auto ticks = log_ticks(1e-3, 1e3, 10);
  ASSERT_EQ(ticks.size(), 7u);
  EXPECT_EQ(ticks[0].label, "10^{\u22123}");
  EXPECT_EQ(ticks[3].label, "1");
  EXPECT_EQ(ticks[6].label, "10^{3}");
  EXPECT_LE(log_ticks(1e-12, 1e12, 6).size(), 6u);
}

TEST(Ticks, FittedLabelsNeverOverlapAtAnyAxisLength) {
  auto width = [](const std::string& s) { return estimate_text_width(s, 10); };
  for (double length : {40.0, 80.0, 150.0, 300.0, 600.0}) {
    for (auto [lo, hi] : {std::pair{0.2, 1.8}, {-105.0, 3.0}, {12345.0, 98765.0}, {-0.001, 0.002}}) {
      auto ticks = fit_ticks(lo, hi, AxisScale::linear, length, width, 10);
      ASSERT_FALSE(ticks.empty());
      EXPECT_FALSE(tick_labels_overlap(ticks, lo, hi, AxisScale::linear, length, width, 10))
          << "length " << length << " range " << lo << ".." << hi;
    }
  }
}

TEST(Ticks, FittedTicksUseTheRoomThereIs) {
  auto width = [](const std::string& s) { return estimate_text_width(s, 10); };
  EXPECT_GE(fit_ticks(0.2, 1.8, AxisScale::linear, 400, width, 10).size(), 8u);
  EXPECT_LE(fit_ticks(0.2, 1.8, AxisScale::linear, 60, width, 10).size(), 3u);
}

TEST(Ticks, TextWidthEstimateCountsCodePointsNotBytes) {
  EXPECT_DOUBLE_EQ(estimate_text_width("Ω", 10), estimate_text_width("x", 10));
  EXPECT_LT(estimate_text_width("ω_n", 10), estimate_text_width("ωn", 10));
}

}  // namespace
}  // namespace whirl
