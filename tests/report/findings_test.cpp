#include "report/findings.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "report/comparison.hpp"
#include "study/study.hpp"

namespace whirl {
namespace {

FindingFacts full_facts() {
  FindingFacts f;
  f.delay = DelayFact{"PD", "TVS", 0.425, 0.705, 0.28, 0.42, 0.70, 0.28, 0.0102};
  f.mean_gain = MeanGainFact{"PD-mean", 1.8, 0.7040, 0.9946, 0.001};
  StrikeFact s;
  s.entries = {
      {"TVS", {0.73, 1.51, 411}, 0.78, 1}, {"PD-mean", {0.73, 1.51, 411}, 0.78, 1}, {"PD", {0.50, 0.68, 95}, 0.18, 2}};
  f.strike = s;
  f.detail = DetailFact{0.55,
                        {"4", "5", "6", "8", "9"},
                        {{"PD", parse_response_class("period-5"), parse_response_class("struck-stator"), 25.6},
                         {"TVS", parse_response_class("period-1"), parse_response_class("period-1"), std::nullopt}}};
  f.claims = ClaimTally{2, 1, 3};
  f.hysteresis = HysteresisFact{"PD", {0.50, 0.68, Regime::struck, Regime::synchronous}, 1, std::nullopt};
  return f;
}

TEST(Findings, RankTheDelayFirstAndKeepAtMostSix) {
  const auto findings = word_findings(full_facts());
  ASSERT_EQ(findings.size(), 6u);
  std::vector<std::string> ids;
  for (const auto& f : findings) ids.push_back(f.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"onset-delay", "mean-gain", "strike-band", "detail-speed", "claims",
                                           "hysteresis"}));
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
  EXPECT_NE(strike.sentence.find("TVS and PD-mean strike the stator over Ω ≈ 0.73–1.51"), std::string::npos)
      << strike.sentence;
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

TEST(Findings, DelayStatusBoundariesAreOneAndThreeTolerancesInclusive) {
  FindingFacts f;
  // Binary-exact numbers, so that |delay − paper| equals the tolerance (or three of them) exactly.
  f.delay = DelayFact{"PD", "TVS", 0.25, 0.5, 0.25, std::nullopt, std::nullopt, 0.375, 0.125};
  f.delay->delay = 0.5;  // 0.125 off: one tolerance
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::reproduced);
  f.delay->delay = 0.75;  // 0.375 off: three tolerances
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::partly);
  f.delay->delay = 0.0;  // 0.375 below: the distance counts, not its sign
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::partly);
  f.delay->delay = 0.875;
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::differs);
  EXPECT_DOUBLE_EQ(word_findings(f)[0].numbers["difference"].get<double>(), 0.5);
}

// The finding judges the delay by the check's rule (report/status.hpp): 0.4353 − 0.4253 is 0.01 as printed
// and a hair more in binary — reproduced, as `--check` passes it; the least bit beyond the slack is partly.
TEST(Findings, DelayStatusAtTheToleranceAgreesWithTheCheck) {
  FindingFacts f;
  f.delay = DelayFact{"PD", "TVS", 0.25, 0.5, 0.4353, std::nullopt, std::nullopt, 0.4253, 0.01};
  ASSERT_GT(0.4353 - 0.4253, 0.01);
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::reproduced);
  f.delay->delay = 0.4253 + 0.01 * (1.0 + 1e-6);
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::partly);
  f.delay->delay = 0.4253 + 0.03 * (1.0 + 1e-10);  // three tolerances, within the slack
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::partly);
  f.delay->delay = 0.4253 + 0.03 * (1.0 + 1e-6);
  EXPECT_EQ(word_findings(f)[0].status, FindingStatus::differs);
}

TEST(Findings, DelaySentenceNamesTheModulatedControllerFirstWithBothOnsets) {
  FindingFacts f;
  f.delay = DelayFact{"PD", "TVS", 0.425, 0.7051, 0.2801, 0.42, 0.70, 0.28, 0.02};
  const Finding d = word_findings(f)[0];
  EXPECT_EQ(d.sentence,
            "TVS keeps the response synchronous up to Ω = 0.705, PD only up to 0.425: an onset delay of 0.280 "
            "against the paper's 0.28 (0.42 to 0.70).");
  EXPECT_DOUBLE_EQ(d.numbers["baseline_onset"].get<double>(), 0.425);
  EXPECT_DOUBLE_EQ(d.numbers["modulated_onset"].get<double>(), 0.7051);
}

TEST(Findings, ModulationShiftIsWordedBySignAndSize) {
  FindingFacts f;
  f.mean_gain = MeanGainFact{"PD-mean", 1.8, 0.70, 0.75, 0.02};
  EXPECT_NE(word_findings(f)[0].sentence.find("explains 75% of the delay"), std::string::npos)
      << word_findings(f)[0].sentence;
  EXPECT_NE(word_findings(f)[0].sentence.find("the modulation P2 cos Ωτ adds 0.020."), std::string::npos)
      << word_findings(f)[0].sentence;
  f.mean_gain->modulation_shift = -0.02;
  EXPECT_NE(word_findings(f)[0].sentence.find("takes away 0.020."), std::string::npos) << word_findings(f)[0].sentence;
  f.mean_gain->modulation_shift = 0.0004;
  EXPECT_NE(word_findings(f)[0].sentence.find("adds almost nothing (+0.0004)."), std::string::npos)
      << word_findings(f)[0].sentence;
}

TEST(Findings, StrikeFactTakesTheWidestBandOfEachControllerAndRanksControllersByWidth) {
  Comparison c;
  const auto chain_of = [](const std::vector<ResponseKind>& kinds) {
    ChainResult chain;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      SpeedResult s;
      s.Omega = 0.1 * (i + 1);
      s.classification.response = {kinds[i], kinds[i] == ResponseKind::periodic ? 1 : 0};
      chain.speeds.push_back(s);
    }
    return chain;
  };
  const ResponseKind p = ResponseKind::periodic, st = ResponseKind::struck_stator;
  c.envelope = {controller_envelope("pd", "PD", {chain_of({p, st, p, st, st, st, p})}),  // widest 0.4–0.6, 2 bands
                controller_envelope("tvs", "TVS", {chain_of({p, p, p, p, p, p, p})}),    // never strikes
                controller_envelope("m", "PD-mean", {chain_of({st, st, st, st, p, p, p})})};  // 0.1–0.4
  const FindingFacts facts = gather_facts(Study{}, c);
  ASSERT_TRUE(facts.strike.has_value());
  ASSERT_EQ(facts.strike->entries.size(), 2u);
  EXPECT_EQ(facts.strike->entries[0].label, "PD-mean");
  EXPECT_NEAR(facts.strike->entries[0].width, 0.4, 1e-12);
  EXPECT_EQ(facts.strike->entries[1].label, "PD");
  EXPECT_DOUBLE_EQ(facts.strike->entries[1].band.from, 0.4);
  EXPECT_NEAR(facts.strike->entries[1].width, 0.3, 1e-12);
  EXPECT_EQ(facts.strike->entries[1].bands, 2);
  EXPECT_EQ(facts.strike->never_struck, std::vector<std::string>{"TVS"});
  const auto findings = word_findings(facts);
  const auto strike =
      std::find_if(findings.begin(), findings.end(), [](const Finding& f) { return f.id == "strike-band"; });
  ASSERT_NE(strike, findings.end());
  EXPECT_NE(strike->sentence.find(
                "PD-mean strikes the stator over Ω ≈ 0.10–0.40, a band 1.3 times as wide as PD's 0.40–0.60"),
            std::string::npos)
      << strike->sentence;
  EXPECT_NE(strike->sentence.find("(widest bands; 1 narrower struck band elsewhere)"), std::string::npos)
      << strike->sentence;
}

TEST(Findings, HysteresisFactIsTheWidestBandOverAllControllers) {
  Comparison c;
  const auto chain_of = [](Direction d, const std::vector<ResponseKind>& kinds) {
    ChainResult chain;
    chain.spec.direction = d;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      SpeedResult s;
      s.Omega = 0.1 * (i + 1);
      s.classification.response = {kinds[i], kinds[i] == ResponseKind::periodic ? 1 : 0};
      chain.speeds.push_back(s);
    }
    return chain;
  };
  const ResponseKind p = ResponseKind::periodic, q = ResponseKind::quasi_periodic;
  c.envelope = {
      controller_envelope("pd", "PD", {chain_of(Direction::up, {p, q, p, p}), chain_of(Direction::down, {p, p, p, p})}),
      controller_envelope("tvs", "TVS",
                          {chain_of(Direction::up, {p, q, q, q}), chain_of(Direction::down, {p, p, p, q})})};
  const FindingFacts facts = gather_facts(Study{}, c);
  ASSERT_TRUE(facts.hysteresis.has_value());
  EXPECT_EQ(facts.hysteresis->label, "TVS");
  EXPECT_DOUBLE_EQ(facts.hysteresis->band.from, 0.2);
  EXPECT_DOUBLE_EQ(facts.hysteresis->band.to, 0.30000000000000004);
  EXPECT_EQ(facts.hysteresis->controllers, 2);
  EXPECT_EQ(facts.hysteresis->band.up, Regime::non_synchronous);
  EXPECT_EQ(facts.hysteresis->band.down, Regime::synchronous);
}

TEST(Findings, ClaimsTallyCountsEachVerdictAndItsStatusFollowsTheWorst) {
  Comparison c;
  for (Verdict v :
       {Verdict::reproduced, Verdict::partly_reproduced, Verdict::not_found, Verdict::not_found, Verdict::reproduced}) {
    ClaimVerdict verdict;
    verdict.verdict = v;
    c.claims.push_back(verdict);
  }
  const FindingFacts facts = gather_facts(Study{}, c);
  ASSERT_TRUE(facts.claims.has_value());
  EXPECT_EQ(facts.claims->reproduced, 2);
  EXPECT_EQ(facts.claims->partly, 1);
  EXPECT_EQ(facts.claims->not_found, 2);
  FindingFacts all;
  all.claims = ClaimTally{3, 0, 0};
  EXPECT_EQ(word_findings(all)[0].status, FindingStatus::reproduced);
  all.claims = ClaimTally{0, 1, 2};
  EXPECT_EQ(word_findings(all)[0].status, FindingStatus::partly);
  all.claims = ClaimTally{0, 0, 2};
  EXPECT_EQ(word_findings(all)[0].status, FindingStatus::differs);
}

// With a census the envelope finding comes first (a design decision hinges on where the machine may not run),
// states each controller's bands with the worst unsafe fraction and its interval, and the sweep's strike band is
// no longer a finding of its own.
TEST(Findings, TheCensusEnvelopeRanksFirstAndStatesWhereTheMachineMayNotRun) {
  FindingFacts f = full_facts();
  EnvelopeFact e;
  e.starts = 64;
  e.position_radius = 0.5;
  e.velocity_bound = 0.5;
  e.from = 0.1;
  e.to = 2.0;
  e.entries = {{"PD",
                {{0.10, 0.49, EnvelopeVerdict::safe, {0.0, 0.0, 0.057}, 0.10, 40},
                 {0.50, 0.66, EnvelopeVerdict::no_safe_attractor, {1.0, 0.943, 1.0}, 0.50, 17},
                 {0.67, 2.00, EnvelopeVerdict::safe_if_reached, {0.25, 0.16, 0.37}, 1.90, 134}}},
               {"TVS",
                {{0.10, 0.72, EnvelopeVerdict::safe, {0.0, 0.0, 0.057}, 0.10, 63},
                 {0.73, 1.51, EnvelopeVerdict::safe_if_reached, {0.906, 0.81, 0.956}, 1.2, 79},
                 {1.52, 2.00, EnvelopeVerdict::safe, {0.0, 0.0, 0.057}, 1.52, 49}}}};
  f.envelope = e;
  f.strike.reset();  // gather_facts leaves it out when the census is there
  const auto findings = word_findings(f);
  ASSERT_FALSE(findings.empty());
  EXPECT_EQ(findings[0].id, "operating-envelope");
  EXPECT_EQ(findings[1].id, "onset-delay");
  const std::string& s = findings[0].sentence;
  EXPECT_NE(s.find("64 starts per speed"), std::string::npos) << s;
  EXPECT_NE(s.find("PD has no safe attractor at Ω ≈ 0.50–0.66"), std::string::npos) << s;
  EXPECT_NE(s.find("some starts strike (at worst 25% [16–37%], at Ω = 1.900)"), std::string::npos) << s;
  EXPECT_NE(s.find("TVS has a safe attractor at every census speed"), std::string::npos) << s;
  EXPECT_NE(s.find("over 0.73–1.51 some starts strike (at worst 91% [81–96%]"), std::string::npos) << s;
  EXPECT_EQ(s.find("struck the stator over"), std::string::npos) << s;
  for (const auto& g : findings) EXPECT_NE(g.id, "strike-band");
  EXPECT_EQ(findings[0].numbers["controllers"][1]["bands"][1]["verdict"], "safe-if-reached");
}

// A hysteresis band whose strike the census contradicts says so: the strike is the start rule's.
TEST(Findings, AHysteresisStrikeWithASafeCensusAttractorIsCalledTheStartRule) {
  HysteresisFact h{"PD", {1.758, 2.0, Regime::synchronous, Regime::struck}, 1, SpeedBand{1.76, 2.0, 25}};
  FindingFacts f;
  f.hysteresis = h;
  const auto findings = word_findings(f);
  ASSERT_EQ(findings.size(), 1u);
  EXPECT_NE(findings[0].sentence.find("the strike there is the sweep's start rule, not the machine: the census "
                                      "finds a safe attractor at Ω ≈ 1.76–2.00"),
            std::string::npos)
      << findings[0].sentence;
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

// The paper study's facts: PD-mean measures the mean-gain step directly (onset 0.728 against PD's 0.425:
// +0.303, the whole delay), while a linear fit on the TVS P1 map over 1.4–2.0, extrapolated to PD's
// p = 1.255, would say +0.205. Only the direct value may be stated.
FindingFacts paper_like_facts(bool steps_inside) {
  FindingFacts f;
  f.delay = DelayFact{"PD", "TVS", 0.425, 0.728, 0.303, 0.42, 0.70, 0.28, 0.01};
  f.mean_gain = MeanGainFact{"PD-mean", 1.8, 0.728, 1.0, 0.0};
  MapFact m;
  m.mean_name = "P1";
  m.mean_slope = 0.376, m.modulation_slope = 0.0;
  m.mean_step = 0.545, m.modulation_step = 0.05;
  m.mean_shift = 0.376 * 0.545, m.modulation_shift = 0.0, m.mean_share = 1.0;
  m.mean_rows = 13, m.modulation_rows = 13;
  m.verdict = OnsetDriver::mean_gain;
  m.mean_from = steps_inside ? 1.2 : 1.4, m.mean_to = 2.0, m.modulation_from = 0.0, m.modulation_to = 0.12;
  m.steps_inside = steps_inside;
  f.maps = m;
  return f;
}

const Finding* find(const std::vector<Finding>& findings, const std::string& id) {
  for (const Finding& f : findings)
    if (f.id == id) return &f;
  return nullptr;
}

TEST(Findings, NoTwoFindingsStateDifferentValuesOfOneQuantity) {
  for (const bool inside : {false, true}) {
    const auto findings = word_findings(paper_like_facts(inside));
    EXPECT_TRUE(conflicting_quantities(findings).empty()) << conflicting_quantities(findings).front();
    const Finding* mean = find(findings, "mean-gain");
    const Finding* maps = find(findings, "onset-maps");
    ASSERT_TRUE(mean && maps);
    // The mean-gain shift is the direct comparison's +0.303, stated once; the maps give slopes over their ranges.
    EXPECT_NEAR(mean->quantities.at("onset_shift.mean_gain"), 0.303, 1e-12);
    EXPECT_EQ(maps->quantities.count("onset_shift.mean_gain"), 0u);
    EXPECT_EQ(maps->sentence.find("0.205"), std::string::npos) << maps->sentence;
    EXPECT_NE(maps->sentence.find("over P1 = " + std::string(inside ? "1.2" : "1.4") + "–2"), std::string::npos)
        << maps->sentence;
  }
  const std::vector<Finding> outside = word_findings(paper_like_facts(false));
  EXPECT_NE(find(outside, "onset-maps")->sentence.find("do not measure it"), std::string::npos);
}

TEST(Findings, WithoutTheControlCaseTheMapsStateTheShiftOnlyForAStepInsideThem) {
  FindingFacts f = paper_like_facts(true);
  f.mean_gain.reset();
  std::vector<Finding> findings = word_findings(f);
  const Finding* maps = find(findings, "onset-maps");
  ASSERT_TRUE(maps);
  EXPECT_NEAR(maps->quantities.at("onset_shift.mean_gain"), 0.376 * 0.545, 1e-12);
  EXPECT_NE(maps->sentence.find("shifts it by +0.205"), std::string::npos) << maps->sentence;
  f = paper_like_facts(false);
  f.mean_gain.reset();
  findings = word_findings(f);
  maps = find(findings, "onset-maps");
  ASSERT_TRUE(maps);
  EXPECT_EQ(maps->quantities.count("onset_shift.mean_gain"), 0u);
  EXPECT_EQ(maps->sentence.find("shifts it"), std::string::npos) << maps->sentence;
}

TEST(Findings, ConflictingQuantitiesNamesTheQuantityAndBothFindings) {
  Finding a, b;
  a.id = "mean-gain", b.id = "onset-maps";
  a.quantities = {{"onset_shift.mean_gain", 0.303}};
  b.quantities = {{"onset_shift.mean_gain", 0.205}};
  const auto conflicts = conflicting_quantities({a, b});
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_NE(conflicts[0].find("onset_shift.mean_gain"), std::string::npos);
  EXPECT_NE(conflicts[0].find("(onset-maps)"), std::string::npos);
  b.quantities = {{"onset_shift.mean_gain", 0.303}};
  EXPECT_TRUE(conflicting_quantities({a, b}).empty());
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

// Every number of a text, as written: "0.303", "1,513", "+0.529", "100".
std::vector<std::string> numbers_in(const std::string& text) {
  std::vector<std::string> out;
  std::string current;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ' ';
    const bool digit = c >= '0' && c <= '9';
    const bool inner =
        !current.empty() && (c == '.' || c == ',') && i + 1 < text.size() && text[i + 1] >= '0' && text[i + 1] <= '9';
    if (digit || inner)
      current += c;
    else if (!current.empty())
      out.push_back(current), current.clear();
  }
  return out;
}

// The first screen shows a finding's lead and folds the whole sentence under it: the lead is short and states no
// number the sentence does not (it leaves facts out, never adds or changes one), with the study's units too.
TEST(Findings, ALeadIsShortAndStatesOnlyNumbersOfItsSentence) {
  FindingFacts f = full_facts();
  EnvelopeFact e;
  e.starts = 64, e.position_radius = 0.5, e.velocity_bound = 0.5, e.from = 0.1, e.to = 2.0;
  e.entries = {{"PD",
                {{0.10, 0.49, EnvelopeVerdict::safe, {0.0, 0.0, 0.057}, 0.10, 40},
                 {0.50, 0.66, EnvelopeVerdict::no_safe_attractor, {1.0, 0.943, 1.0}, 0.50, 17},
                 {0.67, 2.00, EnvelopeVerdict::safe_if_reached, {0.25, 0.16, 0.37}, 1.90, 134}}},
               {"TVS", {{0.10, 2.00, EnvelopeVerdict::safe, {0.0, 0.0, 0.057}, 0.10, 63}}}};
  f.envelope = e;
  f.strike.reset();
  f.units = PhysicalUnits{0.5e-3, 10.0, 2.0, std::sqrt(1e5)};
  f.delay->rpm_per_omega = f.units->rpm_scale();
  int leads = 0;
  for (const Finding& g : word_findings(f)) {
    if (g.lead.empty()) continue;
    ++leads;
    EXPECT_LT(g.lead.size(), g.sentence.size()) << g.id;
    EXPECT_LE(g.lead.size(), 240u) << g.id << ": " << g.lead;
    const std::vector<std::string> whole = numbers_in(g.sentence);
    for (const std::string& n : numbers_in(g.lead))
      EXPECT_NE(std::find(whole.begin(), whole.end(), n), whole.end())
          << g.id << ": the lead states " << n << ", the sentence does not: " << g.lead << " | " << g.sentence;
  }
  EXPECT_GE(leads, 3);
  const auto findings = word_findings(f);
  EXPECT_EQ(findings[0].lead,
            "The machine may not run where no start settles safely: PD at Ω ≈ 0.50–0.66 (1,510–1,993 "
            "rpm); the others have a safe attractor at every census speed.")
      << findings[0].lead;
}

}  // namespace
}  // namespace whirl
