#include "output/summary.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../synthetic_study.hpp"

namespace whirl {
namespace {

nlohmann::json summary_of(const synthetic::Synthetic& s) {
  return summary_json(s.study, s.results, compare_with_paper(s.study, s.results), FigureSet{}, Provenance{}, 0);
}

TEST(Summary, OnsetsPerDirectionAreTheRefinedOnesAndTheGridOnesAreKeptApart) {
  const nlohmann::json j = summary_of(synthetic::synthetic());
  const nlohmann::json& pd = j["controllers"]["pd"];
  EXPECT_DOUBLE_EQ(pd["onset"]["up"].get<double>(), 0.4253);
  EXPECT_DOUBLE_EQ(pd["onset"]["down"].get<double>(), 0.4101);
  EXPECT_DOUBLE_EQ(pd["onset_grid"]["up"]["grid"].get<double>(), 0.43);
  EXPECT_DOUBLE_EQ(pd["onset_grid"]["up"]["last_synchronous"].get<double>(), 0.42);
  EXPECT_EQ(pd["onset_grid"]["up"]["class_after"], "period-2");
  EXPECT_TRUE(j["controllers"]["tvs"]["onset"]["down"].is_null()) << "no downward sweep: null, not absent";
  EXPECT_EQ(pd["kind"], "pd");
  EXPECT_DOUBLE_EQ(pd["gains"]["p"].get<double>(), 1.255);
  EXPECT_FALSE(pd["gains"].contains("P1"));
  EXPECT_DOUBLE_EQ(j["controllers"]["tvs"]["gains"]["P2"].get<double>(), 0.05);
}

TEST(Summary, IntervalsAreTheUpwardSweepsWhateverTheChainOrder) {
  synthetic::Synthetic s = synthetic::synthetic();
  ControllerResults& pd = s.results.controllers[1];
  std::swap(pd.chains[0], pd.chains[1]);
  std::swap(pd.onsets[0], pd.onsets[1]);
  const nlohmann::json j = summary_of(s);
  const nlohmann::json& intervals = j["controllers"]["pd"]["intervals"];
  ASSERT_EQ(intervals.size(), 4u);  // period-1, period-2, quasi-periodic, struck-stator going up
  EXPECT_EQ(intervals[0]["class"], "period-1");
  EXPECT_DOUBLE_EQ(intervals[0]["to"].get<double>(), 0.42);
  EXPECT_EQ(intervals[1]["class"], "period-2");
  EXPECT_EQ(j["controllers"]["pd"]["intervals_by_direction"]["down"][1]["class"], "quasi-periodic");
  EXPECT_DOUBLE_EQ(j["controllers"]["pd"]["onset"]["up"].get<double>(), 0.4253);
}

TEST(Summary, ComparisonCarriesTheDelayTheDifferencesAndTheSplitThatAddUp) {
  const nlohmann::json j = summary_of(synthetic::synthetic());
  const nlohmann::json& c = j["comparison"];
  EXPECT_EQ(c["baseline"], "pd");
  EXPECT_EQ(c["modulated"], "tvs");
  EXPECT_NEAR(c["delay"].get<double>(), 0.2798, 1e-12);
  EXPECT_NEAR(c["differences"]["delay"].get<double>(), 0.2798 - 0.28, 1e-12);
  EXPECT_NEAR(c["differences"]["onset"]["pd"].get<double>(), 0.0053, 1e-12);
  EXPECT_FALSE(c["differences"]["onset"].contains("pd-mean")) << "no paper onset: no difference";
  const nlohmann::json& split = c["mean_gain_split"];
  EXPECT_EQ(split["controller"], "pd-mean");
  EXPECT_NEAR(split["share_mean_gain"].get<double>() + split["share_modulation"].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(split["share_mean_gain"].get<double>(), (0.6952 - 0.4253) / 0.2798, 1e-12);
  EXPECT_DOUBLE_EQ(c["paper"]["delay"].get<double>(), 0.28);
}

TEST(Summary, ClaimStatusIsTheChecksVerdictForThatClaim) {
  const nlohmann::json j = summary_of(synthetic::synthetic());
  const nlohmann::json& claims = j["comparison"]["claims"];
  ASSERT_EQ(claims.size(), 6u);
  EXPECT_EQ(claims[0]["status"], "fail");          // partly reproduced
  EXPECT_EQ(claims[2]["status"], "pass");          // reproduced at 80 %
  EXPECT_EQ(claims[5]["status"], "not-compared");  // no sweep speed in the range
  EXPECT_EQ(claims[2]["verdict"], "reproduced");
  EXPECT_DOUBLE_EQ(claims[0]["fraction"].get<double>(), 0.4);
  EXPECT_EQ(j["status"]["overall"], "fail");
  // Pass: the onsets of pd (+0.0053) and tvs (+0.0051) and the delay (−0.0002), within 0.01 and 0.02, and the
  // two reproduced claims; fail: the two partly reproduced and the one not found; not compared: the one outside.
  EXPECT_EQ(j["status"]["counts"]["pass"], 5);
  EXPECT_EQ(j["status"]["counts"]["fail"], 3);
  EXPECT_EQ(j["status"]["counts"]["not-compared"], 1);
}

TEST(Summary, EnvelopeBandsAndHysteresisAreThoseOfTheComparison) {
  const nlohmann::json j = summary_of(synthetic::synthetic());
  const nlohmann::json& pd = j["envelope"]["pd"];
  const nlohmann::json& struck = pd["directions"]["up"]["struck-stator"];
  ASSERT_EQ(struck.size(), 1u);
  EXPECT_DOUBLE_EQ(struck[0]["from"].get<double>(), 0.50);
  EXPECT_DOUBLE_EQ(struck[0]["to"].get<double>(), 0.80);
  EXPECT_EQ(struck[0]["speeds"], 31);
  ASSERT_EQ(pd["hysteresis"].size(), 1u);
  EXPECT_EQ(pd["hysteresis"][0]["up"], "synchronous");
  EXPECT_EQ(pd["hysteresis"][0]["down"], "non-synchronous");
  EXPECT_EQ(j["findings"][0]["id"], "onset-delay");
}

}  // namespace
}  // namespace whirl
