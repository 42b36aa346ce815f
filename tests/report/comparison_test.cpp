#include "report/comparison.hpp"

#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "../synthetic_study.hpp"
#include "base/number_text.hpp"

namespace whirl {
namespace {

using synthetic::Synthetic;
using synthetic::synthetic;

const OnsetComparison& onset_of(const Comparison& c, const std::string& name) {
  for (const OnsetComparison& o : c.onsets)
    if (o.controller == name) return o;
  throw std::out_of_range(name);
}

bool has_sentence(const Comparison& c, const std::string& text) {
  for (const std::string& s : c.sentences)
    if (s.find(text) != std::string::npos) return true;
  return false;
}

TEST(Comparison, OnsetsAreTheRefinedOnesAndTheirDifferenceIsOursMinusThePapers) {
  const Synthetic s = synthetic();
  const Comparison c = compare_with_paper(s.study, s.results);
  ASSERT_EQ(c.onsets.size(), 3u);
  EXPECT_EQ(c.onsets[0].controller, "pd-mean");  // study order
  const OnsetComparison& pd = onset_of(c, "pd");
  EXPECT_DOUBLE_EQ(*pd.up, 0.4253);
  EXPECT_DOUBLE_EQ(*pd.down, 0.4101);
  EXPECT_DOUBLE_EQ(*pd.paper, 0.42);
  EXPECT_NEAR(*pd.difference, 0.4253 - 0.42, 1e-15);  // the upward onset, not the downward one
  EXPECT_EQ(pd.class_after, "period-2");
  EXPECT_EQ(pd.beyond, "period-2 0.430–0.440, then quasi-periodic 0.450–0.490");
  EXPECT_NEAR(*onset_of(c, "tvs").difference, 0.7051 - 0.70, 1e-15);
  EXPECT_FALSE(onset_of(c, "pd-mean").paper.has_value());
  EXPECT_FALSE(onset_of(c, "pd-mean").difference.has_value());
  EXPECT_TRUE(has_sentence(c,
                           "PD: the response stops being synchronous at Ω = 0.4253 (upward sweep, refined to 0.0001), "
                           "becoming period-2; the downward sweep keeps the period-1 response only up to 0.4101 "
                           "(hysteresis); the paper states 0.42 (difference +0.0053)"));
}

TEST(Comparison, DelayIsTvsMinusPdBetweenTheControllersThePaperGivesOnsetsFor) {
  const Synthetic s = synthetic();
  const Comparison c = compare_with_paper(s.study, s.results);
  EXPECT_EQ(c.baseline, "pd");  // not pd-mean, the first PD controller in study order
  EXPECT_EQ(c.modulated, "tvs");
  ASSERT_TRUE(c.delay.has_value());
  EXPECT_NEAR(*c.delay, 0.7051 - 0.4253, 1e-15);
  EXPECT_GT(*c.delay, 0.0) << "TVS delays the onset: the delay is positive";
  EXPECT_NEAR(*c.delay_difference, 0.2798 - 0.28, 1e-12);
  EXPECT_TRUE(has_sentence(c, "Onset delay TVS − PD: 0.280 against the paper's 0.28 (difference -0.000)."));
}

TEST(Comparison, DelayFallsBackToTheDownwardOnsetWhenThereIsNoUpwardSweep) {
  Synthetic s = synthetic();
  ControllerResults& pd = s.results.controllers[1];
  pd.chains.erase(pd.chains.begin());
  pd.onsets.erase(pd.onsets.begin());
  const Comparison c = compare_with_paper(s.study, s.results);
  EXPECT_FALSE(onset_of(c, "pd").up.has_value());
  EXPECT_EQ(onset_of(c, "pd").ours(), onset_of(c, "pd").down);  // no upward onset: the downward one counts
  EXPECT_EQ(onset_of(c, "tvs").ours(), onset_of(c, "tvs").up);  // both: the upward one counts
  EXPECT_NEAR(*onset_of(c, "pd").difference, 0.4101 - 0.42, 1e-15);
  EXPECT_NEAR(*c.delay, 0.7051 - 0.4101, 1e-15);
}

TEST(Comparison, MeanGainShareIsTheMeanGainOnsetShiftOverTheDelay) {
  const Synthetic s = synthetic();
  const Comparison c = compare_with_paper(s.study, s.results);
  ASSERT_TRUE(c.split.has_value());
  EXPECT_EQ(c.split->mean_gain_controller, "pd-mean");
  EXPECT_EQ(c.split->mean_gain_label, "PD-mean");
  EXPECT_DOUBLE_EQ(c.split->mean_gain_onset, 0.6952);
  EXPECT_NEAR(c.split->share_mean_gain, (0.6952 - 0.4253) / (0.7051 - 0.4253), 1e-12);  // 96.46 %
  EXPECT_EQ(c.split->mean_gain, 1.8);                                                   // pd-mean's p, the TVS P1
  EXPECT_NEAR(c.split->modulation_shift, 0.7051 - 0.6952, 1e-15);                       // TVS onset − pd-mean onset
  EXPECT_NE(c.split->sentence.find("accounts for 96.5% of the delay"), std::string::npos) << c.split->sentence;
  EXPECT_NE(c.split->sentence.find("delays the onset by a further 0.0099 (+3.5% of the delay)"), std::string::npos)
      << c.split->sentence;
}

// The split reads the study's mean-gain role (study/comparison_roles.hpp): a PD controller off the TVS mean
// gain or damping plays no such role, so there is no split.
TEST(Comparison, MeanGainCaseNeedsTheSameMeanGainAndDamping) {
  Synthetic s = synthetic();
  ASSERT_EQ(s.study.roles.mean_gain, "pd-mean");
  EXPECT_TRUE(compare_with_paper(s.study, s.results).split.has_value());
  s.study.controllers[0].gains.p = 1.7;  // not the TVS mean gain P1 = 1.8
  s.study.roles = infer_roles(s.study.controllers);
  EXPECT_EQ(s.study.roles.mean_gain, "");
  EXPECT_FALSE(compare_with_paper(s.study, s.results).split.has_value());
  s = synthetic();
  s.study.controllers[0].gains.d = 0.05;
  s.study.roles = infer_roles(s.study.controllers);
  EXPECT_FALSE(compare_with_paper(s.study, s.results).split.has_value());
}

TEST(Comparison, ClaimVerdictsCountGridSpeedsInsideTheClaimedRangeWithItsEnds) {
  const Synthetic s = synthetic();
  const Comparison c = compare_with_paper(s.study, s.results);
  ASSERT_EQ(c.claims.size(), 6u);
  const ClaimVerdict& p2 = c.claims[0];
  EXPECT_EQ(p2.speeds, 5);  // 0.42, 0.43, 0.44, 0.45, 0.46: both ends inside
  EXPECT_DOUBLE_EQ(p2.fraction, 0.4);
  EXPECT_EQ(p2.verdict, Verdict::partly_reproduced);
  EXPECT_EQ(p2.found, "period-2 40%, quasi-periodic 40%, period-1 20%");
  EXPECT_EQ(p2.label, "PD");
  EXPECT_DOUBLE_EQ(c.claims[1].fraction, 0.2);
  EXPECT_EQ(c.claims[1].verdict, Verdict::partly_reproduced);
  EXPECT_DOUBLE_EQ(c.claims[2].fraction, 0.8);
  EXPECT_EQ(c.claims[2].verdict, Verdict::reproduced);
  EXPECT_EQ(c.claims[3].found, "quasi-periodic 100%");
  EXPECT_EQ(c.claims[3].verdict, Verdict::reproduced);
  EXPECT_EQ(c.claims[4].verdict, Verdict::not_found);
  EXPECT_EQ(c.claims[4].speeds, 6);
  EXPECT_EQ(c.claims[4].found, "struck-stator 100%");
  EXPECT_EQ(c.claims[5].speeds, 0);
  EXPECT_EQ(c.claims[5].verdict, Verdict::not_found);
  EXPECT_EQ(c.claims[5].found, "no sweep speed in this range");
  EXPECT_TRUE(has_sentence(c,
                           "Paper (Fig. 3a): PD period-2 for 0.42 < Ω < 0.46 — partly reproduced (our upward sweep: "
                           "period-2 40%, quasi-periodic 40%, period-1 20%)."));
}

TEST(Comparison, ClaimsAreJudgedOnTheUpwardSweepAndARareClaimedClassIsStillNamed) {
  Synthetic s = synthetic();
  // Sweeping down PD is quasi-periodic at 0.41–0.42; judged on the down chain the period-1 claim would be 0%.
  std::swap(s.results.controllers[1].chains[0], s.results.controllers[1].chains[1]);
  std::swap(s.results.controllers[1].onsets[0], s.results.controllers[1].onsets[1]);
  s.study.paper.intervals = {{"pd", 0.40, 0.52, parse_response_class("period-2"), ""}};
  const Comparison c = compare_with_paper(s.study, s.results);
  ASSERT_EQ(c.claims.size(), 1u);
  // 13 speeds: 3 period-1, 2 period-2, 5 quasi-periodic, 3 struck — period-2 ranks fourth but is named.
  EXPECT_EQ(c.claims[0].speeds, 13);
  EXPECT_EQ(c.claims[0].found,
            "quasi-periodic 38%, period-1 23%, struck-stator 23%; period-2 at 2 speeds from Ω = 0.4300");
  EXPECT_EQ(c.claims[0].verdict, Verdict::not_found);  // 2 of 13 = 15 %
}

TEST(Comparison, EnvelopeAndFindingsComeFromTheSameRun) {
  const Synthetic s = synthetic();
  const Comparison c = compare_with_paper(s.study, s.results);
  ASSERT_EQ(c.envelope.size(), 3u);
  EXPECT_EQ(c.envelope[1].controller, "pd");
  ASSERT_EQ(c.envelope[1].hysteresis.size(), 1u);
  EXPECT_DOUBLE_EQ(c.envelope[1].hysteresis[0].from, 0.41);
  EXPECT_DOUBLE_EQ(c.envelope[1].hysteresis[0].to, 0.42);
  EXPECT_EQ(c.envelope[1].hysteresis[0].up, Regime::synchronous);
  EXPECT_EQ(c.envelope[1].hysteresis[0].down, Regime::non_synchronous);
  ASSERT_FALSE(c.findings.empty());
  const Finding& delay = c.findings.front();
  EXPECT_EQ(delay.id, "onset-delay");
  EXPECT_NEAR(delay.numbers["delay"].get<double>(), 0.2798, 1e-12);
  EXPECT_DOUBLE_EQ(delay.numbers["baseline_onset"].get<double>(), 0.4253);
  EXPECT_DOUBLE_EQ(delay.numbers["modulated_onset"].get<double>(), 0.7051);
  EXPECT_EQ(delay.status, FindingStatus::reproduced);  // 0.0002 from the paper's 0.28, tolerance 0.02
  bool mean_gain = false;
  for (const Finding& f : c.findings)
    if (f.id == "mean-gain") {
      mean_gain = true;
      EXPECT_NEAR(f.numbers["modulation_shift"].get<double>(), 0.7051 - 0.6952, 1e-12);
      EXPECT_DOUBLE_EQ(f.numbers["mean_gain"].get<double>(), 1.8);
    }
  EXPECT_TRUE(mean_gain);
}

TEST(Comparison, NoOnsetMeansNoDelayAndSaysSynchronousOverTheSweep) {
  Synthetic s = synthetic();
  s.results.controllers[2].onsets[0] = Onset{};  // TVS synchronous everywhere
  const Comparison c = compare_with_paper(s.study, s.results);
  EXPECT_FALSE(c.delay.has_value());
  EXPECT_FALSE(c.split.has_value());
  EXPECT_TRUE(
      has_sentence(c, "TVS: synchronous over the whole sweep 0.40–0.80, whereas the paper states an onset at 0.70."));
}

// The documented rule (docs/interfaces.md, comparison.claims): reproduced at ≥ 80% of the grid speeds in the
// range, partly at ≥ 20%, else not found — both limits inclusive. A claim over 100 grid speeds of which the
// first `matching` have the claimed class puts the share on each side of each limit.
Verdict verdict_at(int matching) {
  Synthetic s = synthetic();
  ChainResult& up = s.results.controllers[2].chains[0];
  up.speeds.clear();
  up.spec.omegas.clear();
  for (int i = 0; i < 100; ++i) {
    SpeedResult speed;
    speed.Omega = 0.40 + i / 250.0;
    speed.classification.response = synthetic::cls(i < matching ? "period-1" : "quasi-periodic");
    up.spec.omegas.push_back(speed.Omega);
    up.speeds.push_back(speed);
  }
  s.study.paper.intervals = {{"tvs", 0.40, 0.80, parse_response_class("period-1"), ""}};
  const Comparison c = compare_with_paper(s.study, s.results);
  EXPECT_EQ(c.claims.at(0).speeds, 100);
  EXPECT_DOUBLE_EQ(c.claims.at(0).fraction, matching / 100.0);
  return c.claims.at(0).verdict;
}

TEST(Comparison, ClaimIsReproducedFromEightyPercentAndPartlyFromTwentyBothInclusive) {
  EXPECT_EQ(reproduced_share, 0.8);
  EXPECT_EQ(partly_reproduced_share, 0.2);
  EXPECT_EQ(verdict_at(100), Verdict::reproduced);
  EXPECT_EQ(verdict_at(81), Verdict::reproduced);         // just inside
  EXPECT_EQ(verdict_at(80), Verdict::reproduced);         // at the limit: inclusive
  EXPECT_EQ(verdict_at(79), Verdict::partly_reproduced);  // just outside
  EXPECT_EQ(verdict_at(60), Verdict::partly_reproduced);  // between: a 50% rule would call this reproduced
  EXPECT_EQ(verdict_at(50), Verdict::partly_reproduced);
  EXPECT_EQ(verdict_at(21), Verdict::partly_reproduced);
  EXPECT_EQ(verdict_at(20), Verdict::partly_reproduced);  // at the lower limit: inclusive
  EXPECT_EQ(verdict_at(19), Verdict::not_found);          // just below it
  EXPECT_EQ(verdict_at(0), Verdict::not_found);
}

TEST(Comparison, ClaimVerdictOfAShareIsTheDocumentedRule) {
  EXPECT_EQ(claim_verdict(0.8, 5), Verdict::reproduced);
  EXPECT_EQ(claim_verdict(std::nextafter(0.8, 0.0), 5), Verdict::partly_reproduced);
  EXPECT_EQ(claim_verdict(0.2, 5), Verdict::partly_reproduced);
  EXPECT_EQ(claim_verdict(std::nextafter(0.2, 0.0), 5), Verdict::not_found);
  EXPECT_EQ(claim_verdict(1.0, 0), Verdict::not_found);  // no speed to judge
}

// Each controller's first bifurcation on its continued branch, in words: a fold is "a fold", every other type
// "a <type> bifurcation"; the crossing multiplier as re ± |im| i (the upper member of a pair, Im ≥ 0, and a
// real multiplier both read ±; only a negative imaginary part reads −).
TEST(Comparison, TheBifurcationSentenceNamesAFoldAndTheCrossingMultiplier) {
  Synthetic s = synthetic();
  const auto first_bifurcation = [&](std::size_t controller, BifurcationType type, std::complex<double> mu) {
    Bifurcation b;
    b.Omega = 0.7340;
    b.type = type;
    b.multiplier = mu;
    s.results.controllers[controller].stability = StabilityPass{};
    s.results.controllers[controller].stability->bifurcations = {b};
  };
  first_bifurcation(0, BifurcationType::neimark_sacker, {0.4875, 0.8731});
  first_bifurcation(1, BifurcationType::fold, {1.0, 0.0});
  first_bifurcation(2, BifurcationType::period_doubling, {-1.0, -0.05});
  const Comparison c = compare_with_paper(s.study, s.results);
  const std::string arc = ": the period-1 orbit, continued by pseudo-arclength, loses stability at Ω = 0.7340 by ";
  EXPECT_TRUE(has_sentence(c, "PD" + arc + "a fold (crossing multiplier 1.0000 ± 0.0000i)."));
  EXPECT_TRUE(
      has_sentence(c, "PD-mean" + arc + "a Neimark–Sacker bifurcation (crossing multiplier 0.4875 ± 0.8731i)."));
  EXPECT_TRUE(has_sentence(c, "TVS" + arc + "a period doubling bifurcation (crossing multiplier -1.0000 − 0.0500i)."));
}

TEST(Comparison, FixedAndSignedFixedRoundToTheGivenDecimals) {
  EXPECT_EQ(fixed(0.42534, 4), "0.4253");
  EXPECT_EQ(fixed(0.5, 0), "0");  // round half to even, as printf does
  EXPECT_EQ(signed_fixed(0.0053, 4), "+0.0053");
  EXPECT_EQ(signed_fixed(-0.0002, 3), "-0.000");
}

// TVS's Mathieu check in words: every unstable range, in order, at 4 decimals; a stable check gives its
// largest multiplier instead. PD's check is not stated (its gain does not vary).
TEST(Comparison, TheMathieuSentenceNamesEveryUnstableRange) {
  Synthetic s = synthetic();
  MathieuSweep& m = s.results.controllers[2].mathieu;  // tvs
  m.points.resize(3);
  m.stable = false;
  m.unstable_ranges = {{0.1, 0.2}, {0.55, 0.625}};
  const Comparison c = compare_with_paper(s.study, s.results);
  EXPECT_TRUE(has_sentence(c,
                           "TVS Mathieu check (linearised, contact-free): unstable over 0.1000–0.2000, "
                           "0.5500–0.6250 — the paper's stability claim fails there for these gains."));
  m.unstable_ranges = {{0.3, 0.4}};
  EXPECT_TRUE(has_sentence(compare_with_paper(s.study, s.results), "unstable over 0.3000–0.4000 — the paper's"));
  s.results.controllers[1].mathieu = m;  // pd: never stated
  EXPECT_FALSE(has_sentence(compare_with_paper(s.study, s.results), "PD Mathieu check"));
}

}  // namespace
}  // namespace whirl
