#include "report/status.hpp"

#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace whirl {
namespace {

Study study_with_tolerances(double onset, double delay) {
  Study s;
  s.paper.onset_tolerance = onset;
  s.paper.delay_tolerance = delay;
  return s;
}

OnsetComparison onset(const std::string& name, std::optional<double> ours, std::optional<double> paper) {
  OnsetComparison o;
  o.controller = name;
  o.label = name;
  o.up = ours;
  o.paper = paper;
  return o;
}

ClaimVerdict verdict(Verdict verdict, double fraction, int speeds) {
  ClaimVerdict v;
  v.claim.controller = "pd";
  v.claim.from = 0.42;
  v.claim.to = 0.46;
  v.claim.cls = {ResponseKind::periodic, 2};
  v.label = "PD";
  v.verdict = verdict;
  v.fraction = fraction;
  v.speeds = speeds;
  v.found = "quasi-periodic 100%";
  return v;
}

const Check* find(const StatusReport& r, const std::string& id) {
  for (const Check& c : r.checks)
    if (c.id == id) return &c;
  return nullptr;
}

TEST(Status, OnsetPassesWithinTheToleranceAndFailsBeyondIt) {
  Comparison cmp;
  cmp.onsets = {onset("pd", 0.4290, 0.42), onset("tvs", 0.7110, 0.70), onset("pd-mean", 0.69, std::nullopt)};
  const StatusReport r = assess_claims(study_with_tolerances(0.01, 0.02), cmp);
  ASSERT_EQ(r.checks.size(), 2u);  // pd-mean has no paper onset: nothing to hold it to
  EXPECT_EQ(find(r, "onset.pd")->status, CheckStatus::pass);
  EXPECT_NEAR(*find(r, "onset.pd")->difference, 0.009, 1e-12);
  EXPECT_EQ(find(r, "onset.tvs")->status, CheckStatus::fail);
  EXPECT_NE(find(r, "onset.tvs")->detail.find("+0.0110"), std::string::npos) << find(r, "onset.tvs")->detail;
  EXPECT_EQ(r.overall, CheckStatus::fail);
}

TEST(Status, DifferenceEqualToTheToleranceStillPasses) {
  Comparison cmp;
  cmp.onsets = {onset("pd", 0.43, 0.42)};  // 0.43 − 0.42 is 0.01000000000000001 in binary
  EXPECT_EQ(assess_claims(study_with_tolerances(0.01, 0.02), cmp).overall, CheckStatus::pass);
}

// The documented rule (docs/interfaces.md): |difference| ≤ T·(1 + tolerance_slack) is within, inclusive.
TEST(Status, WithinToleranceIsInclusiveToItsSlackAndNotAHairBeyond) {
  EXPECT_EQ(tolerance_slack, 1e-9);
  for (double tolerance : {0.01, 0.02, 1e-4, 0.3}) {
    EXPECT_TRUE(within_tolerance(tolerance, tolerance));
    EXPECT_TRUE(within_tolerance(-tolerance, tolerance));  // a difference either way
    const double edge = tolerance * (1.0 + tolerance_slack);
    EXPECT_TRUE(within_tolerance(edge, tolerance)) << tolerance;
    EXPECT_FALSE(within_tolerance(std::nextafter(edge, 1.0), tolerance)) << tolerance;
    EXPECT_FALSE(within_tolerance(tolerance * (1.0 + 1e-6), tolerance));
  }
  Comparison cmp;
  cmp.onsets = {onset("pd", 0.4351, 0.4251)};  // 0.010000000000000009 in binary: within 0.01
  EXPECT_EQ(assess_claims(study_with_tolerances(0.01, 0.02), cmp).overall, CheckStatus::pass);
  cmp.onsets = {onset("pd", 0.4352, 0.4251)};
  EXPECT_EQ(assess_claims(study_with_tolerances(0.01, 0.02), cmp).overall, CheckStatus::fail);
}

TEST(Status, MissingOnsetOrDelayFailsAgainstAClaimedOne) {
  Comparison cmp;
  cmp.onsets = {onset("pd", std::nullopt, 0.42)};
  cmp.paper_delay = 0.28;
  cmp.baseline = "pd";
  cmp.modulated = "tvs";
  const StatusReport r = assess_claims(study_with_tolerances(0.01, 0.02), cmp);
  EXPECT_EQ(find(r, "onset.pd")->status, CheckStatus::fail);
  EXPECT_NE(find(r, "onset.pd")->detail.find("synchronous over the whole sweep"), std::string::npos);
  EXPECT_EQ(find(r, "delay")->status, CheckStatus::fail);
  EXPECT_FALSE(find(r, "delay")->ours.has_value());
}

TEST(Status, DelayUsesItsOwnTolerance) {
  Comparison cmp;
  cmp.delay = 0.295;
  cmp.paper_delay = 0.28;
  EXPECT_EQ(assess_claims(study_with_tolerances(0.01, 0.02), cmp).overall, CheckStatus::pass);
  EXPECT_EQ(assess_claims(study_with_tolerances(0.01, 0.01), cmp).overall, CheckStatus::fail);
}

TEST(Status, RegimeClaimPassesOnlyWhenReproducedAndIsNotComparedWithoutSpeeds) {
  Comparison cmp;
  cmp.claims = {verdict(Verdict::reproduced, 0.9, 10)};
  EXPECT_EQ(assess_claims(study_with_tolerances(0.01, 0.02), cmp).overall, CheckStatus::pass);
  cmp.claims = {verdict(Verdict::partly_reproduced, 0.5, 10)};
  const StatusReport partly = assess_claims(study_with_tolerances(0.01, 0.02), cmp);
  EXPECT_EQ(partly.overall, CheckStatus::fail);
  EXPECT_EQ(partly.checks[0].id, "regime.pd.period-2.0.420-0.460");
  EXPECT_NE(partly.checks[0].detail.find("50% of 10"), std::string::npos) << partly.checks[0].detail;
  cmp.claims = {verdict(Verdict::not_found, 0.0, 0)};
  EXPECT_EQ(assess_claims(study_with_tolerances(0.01, 0.02), cmp).overall, CheckStatus::not_compared);
}

TEST(Status, NothingToCompareIsNotCompared) {
  const StatusReport r = assess_claims(study_with_tolerances(0.01, 0.02), Comparison{});
  EXPECT_TRUE(r.checks.empty());
  EXPECT_EQ(r.overall, CheckStatus::not_compared);
  const nlohmann::json j = status_json(r);
  EXPECT_EQ(j["overall"], "not-compared");
  EXPECT_EQ(j["counts"]["fail"], 0);
}

// A listed check that fails is expected; one that passes fails the status (strict, like pytest's xfail).
TEST(Status, ExpectedFailuresAreAcceptedAndAnUnexpectedPassFails) {
  Comparison cmp;
  cmp.onsets = {onset("pd", 0.4290, 0.42), onset("tvs", 0.7280, 0.70)};
  cmp.claims = {verdict(Verdict::not_found, 0.0, 2)};
  Study study = study_with_tolerances(0.01, 0.02);
  const std::string regime = "regime.pd.period-2.0.420-0.460";
  study.paper.expected_failures = {{"onset.tvs", "the TVS onset is 0.728"}, {regime, "quasi-periodic there"}};
  const StatusReport r = assess_claims(study, cmp);
  EXPECT_EQ(find(r, "onset.pd")->status, CheckStatus::pass);
  EXPECT_EQ(find(r, "onset.tvs")->status, CheckStatus::expected_fail);
  EXPECT_EQ(find(r, "onset.tvs")->expected_reason, "the TVS onset is 0.728");
  EXPECT_EQ(find(r, regime)->status, CheckStatus::expected_fail);
  EXPECT_EQ(r.overall, CheckStatus::pass);  // exactly the expected ones fail
  const nlohmann::json j = status_json(r);
  EXPECT_EQ(j["counts"]["expected-fail"], 2);
  EXPECT_EQ(j["counts"]["fail"], 0);
  EXPECT_EQ(j["checks"][1]["status"], "expected-fail");
  EXPECT_EQ(j["checks"][1]["expected_failure"], "the TVS onset is 0.728");
  EXPECT_TRUE(j["checks"][0]["expected_failure"].is_null());

  // The TVS onset now agrees with the paper: its listing is stale.
  cmp.onsets[1] = onset("tvs", 0.7050, 0.70);
  const StatusReport fixed = assess_claims(study, cmp);
  EXPECT_EQ(find(fixed, "onset.tvs")->status, CheckStatus::unexpected_pass);
  EXPECT_TRUE(find(fixed, "onset.tvs")->detail.starts_with("fixed: remove it from expected_failures"))
      << find(fixed, "onset.tvs")->detail;
  EXPECT_EQ(fixed.overall, CheckStatus::fail);
  EXPECT_EQ(status_json(fixed)["counts"]["unexpected-pass"], 1);

  // An unlisted failure fails whatever else is listed.
  cmp.onsets[0] = onset("pd", 0.4500, 0.42);
  EXPECT_EQ(assess_claims(study, cmp).overall, CheckStatus::fail);
}

TEST(Status, StudyStatesTheTolerancesAndDelayDefaultsToTwiceTheOnsetOne) {
  const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";
  const Study defaults = load_study(quick);
  EXPECT_DOUBLE_EQ(defaults.paper.onset_tolerance, 0.01);
  EXPECT_DOUBLE_EQ(defaults.paper.delay_tolerance, 0.02);
  const Study set = load_study(quick, {"paper.onset_tolerance=0.005"});
  EXPECT_DOUBLE_EQ(set.paper.delay_tolerance, 0.01);
  EXPECT_DOUBLE_EQ(load_study(quick, {"paper.delay_tolerance=0.05"}).paper.delay_tolerance, 0.05);
  try {
    load_study(quick, {"paper.onset_tolerance=0"});
    FAIL() << "a zero tolerance must be rejected";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("paper.onset_tolerance must be > 0 (got 0)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

Check check_of(const std::string& name, CheckStatus status, const std::string& detail) {
  Check c;
  c.name = name;
  c.status = status;
  c.detail = detail;
  return c;
}

// The page's and the handout's first line: the counts, and a reason that names the first failing check.
TEST(StatusLine, CountsTheChecksAndNamesTheFirstFailure) {
  StatusReport r;
  r.checks = {check_of("PD onset", CheckStatus::pass, ""), check_of("TVS onset", CheckStatus::fail, "ours 0.7280"),
              check_of("delay", CheckStatus::expected_fail, "")};
  r.overall = CheckStatus::fail;
  StatusLine line = status_line(r);
  EXPECT_EQ(line.word, "fail");
  EXPECT_EQ(line.counts, "1 passed, 1 failed, 1 failed as expected");
  EXPECT_EQ(line.reason, "Failed: TVS onset — ours 0.7280.");
  EXPECT_EQ(line.css, "not-found");
  r.checks[1].status = CheckStatus::pass;
  r.overall = CheckStatus::pass;
  line = status_line(r);
  EXPECT_EQ(line.counts, "2 passed, 1 failed as expected");
  EXPECT_NE(line.reason.find("The one failure is one the study expects"), std::string::npos) << line.reason;
  EXPECT_EQ(line.css, "reproduced");
}

}  // namespace
}  // namespace whirl
