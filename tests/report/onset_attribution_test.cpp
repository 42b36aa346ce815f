#include "report/onset_attribution.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "../synthetic_map.hpp"

namespace whirl {
namespace {

TEST(OnsetAttribution, AttributionSaysMeanGainWhenOnlyTheMeanGainMovesTheOnset) {
  const MapResult mean = linear_map("controller.tvs.P1", {1.3, 1.5, 1.8}, 0.1, 0.5);
  const MapResult flat = linear_map("controller.tvs.P2", {0.0, 0.05, 0.1}, 0.7, 0.01);
  const auto a = attribute_onset(mean, flat, 1.3, 1.8, 0.05);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->steps_inside);
  EXPECT_EQ(a->verdict, OnsetDriver::mean_gain);
  EXPECT_NEAR(a->mean_shift, 0.25, 1e-12);
  EXPECT_NEAR(a->modulation_shift, 0.0005, 1e-12);
  EXPECT_NE(a->sentence.find("follows the mean gain"), std::string::npos) << a->sentence;
  // Slopes at three decimals, each with the rows and range it was fitted on.
  EXPECT_EQ(a->slopes_sentence,
            "Inside the maps the onset moves by 0.500 per unit of mean gain (3 rows, P1 1.3–1.8) and by 0.010 per unit "
            "of P2 (3 rows, 0–0.1).");
}

TEST(OnsetAttribution, AttributionSaysModulationOrBothFromTheShifts) {
  const MapResult weak_mean = linear_map("controller.tvs.P1", {1.3, 1.8}, 0.6, 0.001);
  const MapResult strong = linear_map("controller.tvs.P2", {0.0, 0.1}, 0.7, 3.0);
  EXPECT_EQ(attribute_onset(weak_mean, strong, 1.3, 1.8, 0.05)->verdict, OnsetDriver::modulation);
  const MapResult mean = linear_map("controller.tvs.P1", {1.3, 1.8}, 0.1, 0.3);
  const auto both = attribute_onset(mean, strong, 1.3, 1.8, 0.05);
  EXPECT_EQ(both->verdict, OnsetDriver::both);
  EXPECT_NE(both->sentence.find("follows both the mean gain and the modulation:"), std::string::npos) << both->sentence;
  // summary.json's words for the three (onset_attribution.verdict).
  EXPECT_STREQ(to_string(OnsetDriver::mean_gain), "mean gain");
  EXPECT_STREQ(to_string(OnsetDriver::modulation), "modulation");
  EXPECT_STREQ(to_string(OnsetDriver::both), "both");
  const MapResult one_row = linear_map("controller.tvs.P1", {1.3}, 0.1, 0.3);
  EXPECT_FALSE(attribute_onset(one_row, strong, 1.3, 1.8, 0.05));
}

// docs/maps.md: the mean gain from a share of 80 % on, the modulation up to 20 %, both limits inclusive.
TEST(OnsetAttribution, TheVerdictTurnsAtEightyAndTwentyPercentBothInclusive) {
  EXPECT_EQ(mean_gain_driver_share, 0.8);
  EXPECT_EQ(modulation_driver_share, 0.2);
  EXPECT_EQ(onset_driver(1.0), OnsetDriver::mean_gain);
  EXPECT_EQ(onset_driver(0.81), OnsetDriver::mean_gain);                 // just inside
  EXPECT_EQ(onset_driver(0.8), OnsetDriver::mean_gain);                  // at it: inclusive
  EXPECT_EQ(onset_driver(std::nextafter(0.8, 0.0)), OnsetDriver::both);  // just outside
  EXPECT_EQ(onset_driver(0.5), OnsetDriver::both);
  EXPECT_EQ(onset_driver(std::nextafter(0.2, 1.0)), OnsetDriver::both);  // just outside
  EXPECT_EQ(onset_driver(0.2), OnsetDriver::modulation);                 // at it: inclusive
  EXPECT_EQ(onset_driver(0.19), OnsetDriver::modulation);                // just inside
  EXPECT_EQ(onset_driver(0.0), OnsetDriver::modulation);
}

// The onset is not linear in the gain: a step that starts below the mapped values (PD's p = 1.255 under a P1 map
// over 1.4–2.0) is not extrapolated. The slopes are stated with their ranges; no shift, share or verdict.
TEST(OnsetAttribution, AttributionDoesNotExtrapolateAStepThatLeavesTheMap) {
  const MapResult mean = linear_map("controller.tvs.P1", {1.4, 1.7, 2.0}, 0.1, 0.35);
  const MapResult modulation = linear_map("controller.tvs.P2", {0.0, 0.06, 0.12}, 0.7, 0.2);
  const auto a = attribute_onset(mean, modulation, 1.255, 1.8, 0.05);
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->steps_inside);
  EXPECT_TRUE(std::isnan(a->mean_shift));
  EXPECT_TRUE(std::isnan(a->modulation_shift));
  EXPECT_NEAR(a->mean_slope, 0.35, 1e-12);
  EXPECT_NE(a->sentence.find("P1 1.4–2"), std::string::npos) << a->sentence;
  EXPECT_EQ(a->sentence.find("shifts it by"), std::string::npos) << a->sentence;
  EXPECT_EQ(a->sentence.find("0.205"), std::string::npos) << a->sentence;  // 0.35 × 0.545 extrapolated
  // A modulation step beyond the P2 map is refused alike.
  EXPECT_FALSE(attribute_onset(mean, modulation, 1.5, 1.8, 0.2)->steps_inside);
  EXPECT_TRUE(attribute_onset(mean, modulation, 1.5, 1.8, 0.05)->steps_inside);
}

}  // namespace
}  // namespace whirl
