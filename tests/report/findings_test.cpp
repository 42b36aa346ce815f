#include "report/findings.hpp"

#include <gtest/gtest.h>

namespace whirl {
namespace {

FindingFacts full_facts() {
  FindingFacts f;
  f.delay = DelayFact{"PD", "TVS", 0.425, 0.705, 0.28, 0.42, 0.70, 0.28, 0.0102};
  f.mean_gain = MeanGainFact{"PD-mean", 1.8, 0.7040, 0.9946, 0.001};
  StrikeFact s;
  s.entries = {{"TVS", {0.73, 1.51, 411}, 0.78, 1}, {"PD-mean", {0.73, 1.51, 411}, 0.78, 1}, {"PD", {0.50, 0.68, 95}, 0.18, 2}};
  f.strike = s;
  f.detail = DetailFact{0.55, {"4", "5", "6", "8", "9"},
                        {{"PD", "period-5", "struck-stator", 25.6}, {"TVS", "period-1", "period-1", std::nullopt}}};
  f.claims = ClaimTally{2, 1, 3};
  f.hysteresis = HysteresisFact{"PD", {0.50, 0.68, Regime::struck, Regime::synchronous}, 1};
  return f;
}

TEST(Findings, RankTheDelayFirstAndKeepAtMostSix) {
  const auto findings = word_findings(full_facts());
  ASSERT_EQ(findings.size(), 6u);
  std::vector<std::string> ids;
  for (const auto& f : findings) ids.push_back(f.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"onset-delay", "mean-gain", "strike-band", "detail-speed", "claims", "hysteresis"}));
  EXPECT_EQ(word_findings(full_facts(), 3).size(), 3u);
}

TEST(Findings, WhatContradictsThePaperRanksRightAfterTheHeadline) {
  FindingFacts f = full_facts();
  f.detail->entries.pop_back();  // only PD, which disagrees: the detail finding now contradicts the paper
  f.claims = ClaimTally{0, 0, 6};
  const auto findings = word_findings(f);
  ASSERT_GE(findings.size(), 3u);
  EXPECT_EQ(findings[0].id, "onset-delay");
  EXPECT_EQ(findings[1].id, "detail-speed");
  EXPECT_EQ(findings[1].status, FindingStatus::differs);
  EXPECT_EQ(findings[2].id, "claims");
  EXPECT_EQ(findings[2].status, FindingStatus::differs);
  EXPECT_EQ(findings[3].id, "mean-gain");
}

TEST(Findings, SentencesCarryTheNumbersTheyAreBuiltFrom) {
  const auto findings = word_findings(full_facts());
  const Finding& delay = findings[0];
  EXPECT_EQ(delay.status, FindingStatus::reproduced);  // 0.28 against 0.28
  EXPECT_NE(delay.sentence.find("0.705"), std::string::npos) << delay.sentence;
  EXPECT_NE(delay.sentence.find("the paper's 0.28"), std::string::npos) << delay.sentence;
  const Finding& mean = findings[1];
  EXPECT_TRUE(mean.numbers["share_mean_gain"].is_number());
  EXPECT_NE(mean.sentence.find("99%"), std::string::npos) << mean.sentence;
  const Finding& strike = findings[2];
  // TVS and PD-mean share their band and are named together; 0.78 / 0.18 = 4.3 times PD's.
  EXPECT_NE(strike.sentence.find("TVS and PD-mean strike the stator over Ω ≈ 0.73–1.51"), std::string::npos) << strike.sentence;
  EXPECT_NE(strike.sentence.find("4.3 times as wide as PD's 0.50–0.68"), std::string::npos) << strike.sentence;
  EXPECT_NEAR(strike.numbers["width_ratio"].get<double>(), 0.78 / 0.18, 1e-12);
  const Finding& detail = findings[3];
  EXPECT_EQ(detail.status, FindingStatus::partly);
  EXPECT_NE(detail.sentence.find("Figs 4–6, 8–9"), std::string::npos) << detail.sentence;
  EXPECT_NE(detail.sentence.find("PD strikes the stator at τ = 25.6"), std::string::npos) << detail.sentence;
  EXPECT_EQ(findings[4].status, FindingStatus::partly);
  EXPECT_NE(findings[4].sentence.find("6 stated regimes, 2 reproduced, 1 partly, 3 not found"), std::string::npos);
}

TEST(Findings, DelayStatusFollowsTheDistanceFromThePaper) {
  FindingFacts f;
  f.delay = DelayFact{"PD", "TVS", 0.40, 0.72, 0.32, std::nullopt, std::nullopt, 0.28, 0.01};
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::differs);  // 0.04 off: beyond 3 tolerances
  f.delay->delay = 0.30;
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::partly);
  f.delay->paper_delay.reset();
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::beyond_paper);
}

}  // namespace
}  // namespace whirl
