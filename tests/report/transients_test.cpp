// The report's run-ups and drop in words (report/transients.cpp): each ramp's fate against the report's own
// sweep, the critical-rate bracket per controller from known outcomes, the sentences with rpm/s beside the
// rate when the study has units, and the drop's sentence; and the transient cache entries' exact round trips.
#include "report/transients.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "../synthetic_study.hpp"
#include "pipeline/cache.hpp"

namespace whirl {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A ramp from 0.40 to 0.80 at `rate`: its per-period envelope at radius `radius` every 0.005, up to `strike`
// (NaN: it got through).
RampOutcome ramp(double rate, double radius, double strike = nan, int contacts = 0) {
  RampOutcome o;
  o.from = 0.40, o.to = 0.80, o.rate = rate;
  o.duration = (o.to - o.from) / rate;
  const double end = std::isfinite(strike) ? strike : o.to;
  o.end_tau = (end - o.from) / rate;
  for (double w = 0.40; w <= end + 1e-12; w += 0.005) {
    o.envelope_Omega.push_back(w);
    o.envelope_radius.push_back(radius);
  }
  o.contacts = contacts;
  o.max_radius = radius;
  if (std::isfinite(strike)) {
    o.outcome = Outcome::struck_stator;
    o.strike_Omega = strike;
    o.strike_tau = o.end_tau;
    o.verdict = "strikes-stator";
  } else {
    o.verdict = contacts > 0 ? "contacts" : "passes";
  }
  return o;
}

RunupRun table(const std::string& controller, std::vector<RampOutcome> ramps) {
  RunupRun run;
  run.spec.controller = controller;
  run.spec.from = 0.40, run.spec.to = 0.80;
  for (const RampOutcome& o : ramps) run.spec.rates.push_back(o.rate);
  run.ramps = std::move(ramps);
  return run;
}

const CriticalRate& critical_of(const TransientReport& t, const std::string& controller) {
  for (const CriticalRate& c : t.critical)
    if (c.controller == controller) return c;
  throw std::runtime_error("no critical rate for " + controller);
}

// PD's up sweep strikes from 0.50, so no ramp can follow its branch through: the rates bracket the rate above
// which it gets through on inertia, whatever order the table lists them in.
TEST(Transients, StrikingSlowAndThroughFastBracketTheCriticalRate) {
  synthetic::Synthetic s = synthetic::synthetic();
  s.results.transients.runups = {
      table("pd", {ramp(0.03, 0.4, nan, 2), ramp(1e-3, 0.98, 0.55), ramp(0.02, 0.98, 0.70)})};
  const TransientReport t = transient_report(s.study, s.results);
  ASSERT_EQ(t.ramps.size(), 3u);
  EXPECT_EQ(t.ramps[0].fate, RampFate::inertia);  // it left the branch where the sweep strikes
  ASSERT_TRUE(t.ramps[0].ramp.left_branch_Omega);
  EXPECT_DOUBLE_EQ(*t.ramps[0].ramp.left_branch_Omega, 0.40);  // radius 0.4 against the steady 0: off at once
  EXPECT_EQ(t.ramps[1].fate, RampFate::strikes);
  const CriticalRate& c = critical_of(t, "pd");
  EXPECT_EQ(c.rates, (std::vector<double>{1e-3, 0.02, 0.03}));
  EXPECT_EQ(c.strikes_from, 1e-3);
  EXPECT_EQ(c.strikes_to, 0.02);
  EXPECT_EQ(c.through_from, 0.03);
  EXPECT_TRUE(std::isnan(c.follows_to));
  EXPECT_TRUE(c.monotone);
  EXPECT_EQ(c.strike_omegas, (std::vector<double>{0.55, 0.70}));
  EXPECT_NE(c.sentence.find("it strikes the stator at 0.001 and 0.02 (Ω* = 0.550, 0.700)"), std::string::npos)
      << c.sentence;
  EXPECT_NE(c.sentence.find("Critical rate: between 0.02 and 0.03"), std::string::npos) << c.sentence;
  EXPECT_NE(c.sentence.find("the steady state itself strikes the stator from Ω = 0.500 on the report's up sweep"),
            std::string::npos)
      << c.sentence;
  EXPECT_NE(t.finding.find("PD critical rate 0.02–0.03, slower strikes, faster gets through on inertia"),
            std::string::npos)
      << t.finding;
  EXPECT_NE(t.finding.find("no rate run follows a stable branch through"), std::string::npos) << t.finding;
}

// TVS's up sweep never strikes: a slow ramp at the steady radius follows its branch, so the rates bracket a lower
// critical rate too; a fast ramp 5 times out rides through off its branch.
TEST(Transients, ASlowRampOnItsBranchGivesTheLowerBracket) {
  synthetic::Synthetic s = synthetic::synthetic();
  for (ChainResult& chain : s.results.controllers[2].chains)
    for (SpeedResult& speed : chain.speeds) speed.max_radius = 0.1;
  s.results.transients.runups = {table("tvs", {ramp(1e-3, 0.1), ramp(1e-2, 0.98, 0.75), ramp(0.1, 0.5)})};
  const TransientReport t = transient_report(s.study, s.results);
  EXPECT_EQ(t.ramps[0].fate, RampFate::follows);
  EXPECT_FALSE(t.ramps[0].ramp.left_branch_Omega);
  EXPECT_EQ(t.ramps[2].fate, RampFate::inertia);
  const CriticalRate& c = critical_of(t, "tvs");
  EXPECT_EQ(c.follows_to, 1e-3);
  EXPECT_EQ(c.strikes_from, 1e-2);
  EXPECT_EQ(c.strikes_to, 1e-2);
  EXPECT_EQ(c.through_from, 0.1);
  EXPECT_NE(c.sentence.find("at 0.001 and slower it follows its steady branch"), std::string::npos) << c.sentence;
  EXPECT_NE(c.sentence.find("and a lower one between 0.001 and 0.01, below which it follows the branch"),
            std::string::npos)
      << c.sentence;
  EXPECT_EQ(c.sentence.find("steady state itself strikes"), std::string::npos) << c.sentence;
}

// Rates that bracket nothing are said to bracket nothing.
TEST(Transients, RatesThatBracketNothingSaySo) {
  CriticalRate all;
  all.label = "PD", all.direction = "run-up", all.from = 0.1, all.to = 2.0;
  all.rates = {1e-2, 1e-3};
  all.fates = {RampFate::strikes, RampFate::strikes};
  all.all_strike_omegas = {0.6, 0.55};
  bracket_rates(all);
  EXPECT_EQ(all.rates, (std::vector<double>{1e-3, 1e-2}));
  EXPECT_TRUE(std::isnan(all.through_from));
  EXPECT_NE(critical_rate_sentence(all, std::nullopt).find("the rates bracket no critical rate"), std::string::npos);
  CriticalRate none = all;
  none.fates = {RampFate::inertia, RampFate::follows};
  none.all_strike_omegas = {nan, nan};
  bracket_rates(none);
  EXPECT_TRUE(std::isnan(none.strikes_to));
  EXPECT_NE(critical_rate_sentence(none, std::nullopt).find("gets through at every rate run"), std::string::npos);
  CriticalRate mixed = all;
  mixed.rates = {1e-3, 1e-2, 0.1};
  mixed.fates = {RampFate::strikes, RampFate::inertia, RampFate::strikes};
  mixed.all_strike_omegas = {0.55, nan, 0.9};
  bracket_rates(mixed);
  EXPECT_FALSE(mixed.monotone);
  EXPECT_NE(critical_rate_sentence(mixed, std::nullopt).find("not monotone in the rate"), std::string::npos);
}

// With [units] every rate carries rpm/s = R ω_n² · 60/2π and every speed rpm, from the one PhysicalUnits.
TEST(Transients, WithUnitsTheRateIsInRpmPerSecondToo) {
  synthetic::Synthetic s = synthetic::synthetic();
  s.study.units = PhysicalUnits{0.5e-3, 10.0, 2.0, std::sqrt(1e5)};
  s.results.transients.runups = {table("pd", {ramp(1e-3, 0.98, 0.55), ramp(0.03, 0.4, nan, 1)})};
  const TransientReport t = transient_report(s.study, s.results);
  const double rpm_s = 1e-3 * std::sqrt(1e5) * std::sqrt(1e5) * 60.0 / (2.0 * M_PI);
  EXPECT_NEAR(s.study.units->rpm_per_second(1e-3), rpm_s, 1e-9 * rpm_s);
  EXPECT_NEAR(s.study.units->rate_from_rpm_per_second(rpm_s), 1e-3, 1e-18);
  EXPECT_NE(critical_of(t, "pd").sentence.find("0.001 (955 rpm/s)"), std::string::npos)
      << critical_of(t, "pd").sentence;
  EXPECT_NE(critical_of(t, "pd").sentence.find("0.40–0.80 (1,208–2,416 rpm)"), std::string::npos);
  const nlohmann::json j = transient_summary(t);
  EXPECT_DOUBLE_EQ(j["ramps"][0]["rate_rpm_per_s"].get<double>(), s.study.units->rpm_per_second(1e-3));
  EXPECT_DOUBLE_EQ(j["ramps"][0]["strike_rpm"].get<double>(), s.study.units->rpm(0.55));
  EXPECT_EQ(j["critical_rates"][0]["sentence"], critical_of(t, "pd").sentence);  // one sentence, read twice
  EXPECT_EQ(transient_context(t)["critical"][0]["sentence"], critical_of(t, "pd").sentence);
}

// A drop under a weight the ring cannot carry (W/Kc beyond the pole face) says so.
TEST(Transients, ADropTheRingCannotCarryIsStated) {
  synthetic::Synthetic s = synthetic::synthetic();
  s.study.rotor.Kc = 0.2, s.study.rotor.clearance = 0.5;
  s.study.drop = DropSpec{};
  s.study.drop->controller = "tvs";
  s.study.drop->W = 0.196;
  DropOutcome o;
  o.Omega = 0.55, o.tau_drop = 50, o.supply = "off";
  o.first_impact_tau = 51.42, o.first_impact_speed = 0.334, o.first_impact_force = 0.114;
  o.max_contact_force = 0.114, o.bounces = 1, o.end_tau = 52.12;
  o.settled_state = "struck-stator", o.whirl_direction = "none";
  s.results.transients.drop = o;
  s.results.transients.drop_W = 0.196;
  const TransientReport t = transient_report(s.study, s.results);
  ASSERT_TRUE(t.drop);
  EXPECT_NE(t.drop->sentence.find("under W = 0.196 (drop.W)"), std::string::npos) << t.drop->sentence;
  EXPECT_NE(t.drop->sentence.find("first impact Δτ = 1.42 after the cut"), std::string::npos) << t.drop->sentence;
  EXPECT_NE(t.drop->sentence.find("its static sag W/Kc = 0.980 beyond the clearance c = 0.500"), std::string::npos)
      << t.drop->sentence;
  EXPECT_EQ(transient_summary(t)["drop"]["sentence"], t.drop->sentence);
}

// A drop that settles whirling states the whirl's frequency in ω_n (Hz with units) and against the spin; one
// that diverged says only that; the page's drop cells carry the same numbers with their units.
TEST(Transients, ADropThatSettlesWhirlingStatesItsFrequencyAgainstTheSpin) {
  synthetic::Synthetic s = synthetic::synthetic();
  s.study.units = PhysicalUnits{0.5e-3, 10.0, 2.0, std::sqrt(1e5)};
  s.study.drop = DropSpec{};
  s.study.drop->controller = "tvs";
  DropOutcome o;
  o.Omega = 0.55, o.tau_drop = 50, o.supply = "bias-only";
  o.max_contact_force = 0.05, o.bounces = 3, o.end_tau = 450, o.max_radius = 0.52;
  o.settled_state = "full backward whirl", o.whirl_direction = "backward", o.whirl_frequency = -0.41;
  s.results.transients.drop = o;
  s.results.transients.drop_W = 0.05;
  const TransientReport t = transient_report(s.study, s.results);
  ASSERT_TRUE(t.drop);
  const std::string& sentence = t.drop->sentence;
  // −0.41 ω_n = −0.41 · √1e5 / 2π Hz = −20.6 Hz; −0.41 / 0.55 = −0.745 of the spin.
  EXPECT_NE(sentence.find("the control current cut at τ = 50"), std::string::npos) << sentence;
  EXPECT_NE(sentence.find("it never touched the auxiliary bearing"), std::string::npos) << sentence;
  EXPECT_NE(sentence.find("; it settles full backward whirl, whirling backward at -0.410 ω_n (-20.6 Hz), -0.745× the "
                          "spin."),
            std::string::npos)
      << sentence;
  const nlohmann::json drop = transient_context(t)["drop"];
  EXPECT_EQ(drop["sentence"], sentence);
  EXPECT_EQ(drop["omega"], "0.550 (1,661 rpm)");  // 0.55 · √1e5 · 60 / 2π = 1,660.9 rpm
  EXPECT_EQ(drop["first_impact_force"], "—");     // no impact
  EXPECT_EQ(drop["bounces"], 3);
  EXPECT_EQ(drop["settled"], "full backward whirl");
  EXPECT_EQ(drop["max_radius"], "0.520 (260 µm)");  // 0.52 g0 with g0 = 500 µm

  o.settled_state = "diverged", o.whirl_direction = "none", o.whirl_frequency = nan;
  s.results.transients.drop = o;
  s.study.units.reset();
  const TransientReport diverged = transient_report(s.study, s.results);
  ASSERT_TRUE(diverged.drop);
  EXPECT_NE(diverged.drop->sentence.find("; the run ended diverged."), std::string::npos) << diverged.drop->sentence;
  EXPECT_EQ(diverged.drop->sentence.find("whirling"), std::string::npos) << diverged.drop->sentence;
}

// The handout's block: the critical-rate sentences, then the drop's, then one table row per ramp with the strike
// speed beside a strike; nothing at all without ramps or a drop.
TEST(Transients, TheHandoutBlockListsTheRatesTheDropAndOneRowPerRamp) {
  synthetic::Synthetic s = synthetic::synthetic();
  EXPECT_FALSE(transient_sheet_block(transient_report(s.study, s.results)));
  s.study.units = PhysicalUnits{0.5e-3, 10.0, 2.0, std::sqrt(1e5)};
  s.results.transients.runups = {table("pd", {ramp(1e-3, 0.98, 0.55), ramp(0.03, 0.4, nan, 1)})};
  const TransientReport t = transient_report(s.study, s.results);
  const std::optional<SheetBlock> b = transient_sheet_block(t);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->heading, "Run-up, coast-down and drop");
  ASSERT_EQ(b->items.size(), 1u);  // PD's critical rate; no drop
  EXPECT_EQ(b->items[0].text, critical_of(t, "pd").sentence);
  ASSERT_TRUE(b->table);
  const auto& rows = b->table->rows;
  ASSERT_EQ(rows.size(), 3u);  // the header and the two ramps
  ASSERT_EQ(b->table->widths.size(), rows[0].size());
  double share = 0.0;
  for (const double w : b->table->widths) share += w;
  EXPECT_NEAR(share, 1.0, 1e-12);
  EXPECT_EQ(rows[1][0], t.ramps[0].label);
  EXPECT_EQ(rows[1][1], t.ramps[0].direction + " 0.40–0.80 (1,208–2,416 rpm)");
  EXPECT_EQ(rows[1][2], "0.001 (955 rpm/s)");
  EXPECT_EQ(rows[1][3], "strikes-stator at 0.550 (1,661 rpm)");
  EXPECT_EQ(rows[2][3], "contacts");  // got through: no strike speed
  EXPECT_EQ(rows[2][4], "0.400 (200 µm)");
}

// The cache entries round-trip exactly (doubles as doubles, NaN kept), and a wrong shape throws (discarded).
TEST(Transients, RampAndDropCacheEntriesRoundTripExactly) {
  RampOutcome r = ramp(1.0 / 3.0, 0.123456789012345, 0.7 + 1e-13, 3);
  r.max_radius_Omega = 0.61, r.max_radius_tau = 0.63, r.first_contact_tau = 0.1, r.first_contact_Omega = nan;
  r.contact_time = 0.25, r.max_contact_force = 0.0965, r.max_contact_force_Omega = 0.62;
  r.start_class = {ResponseKind::periodic, 1}, r.start_radius = 0.201;
  r.stats.steps = 12345;
  const nlohmann::json j = nlohmann::json::from_cbor(nlohmann::json::to_cbor(ramp_to_cache(r)));
  const RampOutcome back = ramp_from_cache(j);
  EXPECT_EQ(back.rate, r.rate);
  EXPECT_EQ(back.strike_Omega, r.strike_Omega);
  EXPECT_TRUE(std::isnan(back.first_contact_Omega));
  EXPECT_EQ(back.envelope_radius, r.envelope_radius);
  EXPECT_EQ(back.envelope_Omega, r.envelope_Omega);
  EXPECT_EQ(back.verdict, r.verdict);
  EXPECT_EQ(back.start_class, r.start_class);
  EXPECT_EQ(back.stats.steps, 12345);
  nlohmann::json bad = j;
  bad["envelope_radius"].push_back(1.0);
  EXPECT_THROW(ramp_from_cache(bad), std::exception);

  DropOutcome d;
  d.Omega = 0.55, d.tau_drop = 50, d.supply = "off", d.first_impact_force = 0.1 / 3.0, d.whirl_frequency = -0.41;
  d.contacts = {{51.0, 51.5, 0.11, 0.33}};
  d.history = {{50.0, 0.55, State(0.1, -0.2, 0.3, 1.0 / 7.0), 0.0}, {50.1, 0.55, State(0.11, -0.21, 0.29, 0.1), 0.01}};
  d.settled_state = "bouncing", d.whirl_direction = "backward";
  const DropOutcome e = drop_from_cache(nlohmann::json::from_cbor(nlohmann::json::to_cbor(drop_to_cache(d))));
  EXPECT_EQ(e.first_impact_force, d.first_impact_force);
  EXPECT_TRUE(std::isnan(e.first_impact_tau));
  EXPECT_EQ(e.history.size(), 2u);
  EXPECT_EQ(e.history[0].s[3], 1.0 / 7.0);
  EXPECT_EQ(e.contacts[0].impact_speed, 0.33);
  EXPECT_EQ(e.whirl_direction, "backward");
}

}  // namespace
}  // namespace whirl
