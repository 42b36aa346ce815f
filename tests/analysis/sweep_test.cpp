#include "analysis/sweep.hpp"

#include <cstdint>

#include <gtest/gtest.h>

namespace whirl {
namespace {

std::vector<ChainSpec> small_chains() {
  std::vector<double> omegas;
  for (int i = 0; i < 10; ++i) omegas.push_back(0.38 + 0.012 * i);  // synchronous, rub, quasi-periodic
  const ControllerGains tvs{ControllerKind::tvs, 0.0, 1.8, 0.05, 0.045};
  return {{"pd", ControllerGains{}, Direction::up, omegas},
          {"pd", ControllerGains{}, Direction::down, omegas},
          {"tvs", tvs, Direction::up, omegas}};
}

SweepSettings small_settings() {
  SweepSettings settings;
  settings.simulation.transient_periods = 200;
  settings.simulation.section_points = 24;
  settings.classify.lyapunov.periods = 40;
  return settings;
}

TEST(Sweep, SectionPointsAreBitwiseIdenticalForOneAndTwoThreads) {
  const auto one = run_sweeps(RotorParams{}, small_chains(), small_settings(), 1);
  const auto two = run_sweeps(RotorParams{}, small_chains(), small_settings(), 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t c = 0; c < one.size(); ++c) {
    ASSERT_EQ(one[c].speeds.size(), two[c].speeds.size());
    for (std::size_t i = 0; i < one[c].speeds.size(); ++i) {
      const SpeedResult& a = one[c].speeds[i];
      const SpeedResult& b = two[c].speeds[i];
      EXPECT_EQ(a.classification.response, b.classification.response);
      ASSERT_EQ(a.section.size(), b.section.size());
      for (std::size_t k = 0; k < a.section.size(); ++k)
        EXPECT_TRUE((a.section[k].array() == b.section[k].array()).all());
      const double la = a.classification.lyapunov, lb = b.classification.lyapunov;
      EXPECT_TRUE(la == lb || (std::isnan(la) && std::isnan(lb))) << "Ω = " << a.Omega;
    }
  }
}

TEST(Sweep, ResultsAreInAscendingOmegaWhateverTheDirection) {
  auto chains = small_chains();
  chains.resize(2);
  const auto results = run_sweeps(RotorParams{}, chains, small_settings(), 2);
  for (const ChainResult& chain : results)
    for (std::size_t i = 0; i < chain.speeds.size(); ++i) EXPECT_EQ(chain.speeds[i].Omega, chain.spec.omegas[i]);
  // Started from rest, the lowest speed is the contact-free synchronous response in both directions' ends.
  EXPECT_TRUE(results[0].speeds.front().classification.response.synchronous());
  EXPECT_TRUE(results[1].speeds.front().classification.response.synchronous());
}

// A speed that exhausts its step budget is a result with its reason, whichever integration ran out: the
// simulation itself, the Newton shooting, or the Lyapunov estimate.
TEST(Sweep, ATinyStepBudgetMakesASpeedUnresolvedWithItsReason) {
  SweepSettings settings = small_settings();
  settings.simulation.solver.step_budget = 50;
  const State start(0.01, 0.0, 0.0, 0.0);
  settings.simulation.initial_state = start;
  const SpeedResult speed = analyse_speed(RotorParams{}, ControllerGains{}, 0.45, start, settings);
  EXPECT_EQ(speed.classification.response.label(), "unresolved");
  EXPECT_FALSE(speed.classification.response.synchronous());
  EXPECT_NE(speed.classification.evidence.find("step budget of 50 steps exhausted at τ = "), std::string::npos)
      << speed.classification.evidence;
  EXPECT_EQ(speed.stats.attempts(), 50);
  EXPECT_TRUE((speed.final_state.array() == start.array()).all()) << "the chain goes on from the initial state";

  // Enough for the run, not for its classification: the shooting, then the Lyapunov estimate, runs out.
  const RotorSystem system(RotorParams{}, ControllerGains{}, 0.44);
  const OrbitRun run = run_orbit(RotorParams{}, ControllerGains{}, 0.44, small_settings().simulation);
  ASSERT_EQ(run.outcome, Outcome::running);
  SolverSettings tight_budget;
  tight_budget.step_budget = run.stats.attempts() + 10;
  const Classification shot = classify(system, run, tight_budget, settings.classify);
  EXPECT_EQ(shot.response.kind, ResponseKind::unresolved);
  EXPECT_NE(shot.evidence.find("exhausted at τ = "), std::string::npos) << shot.evidence;
  EXPECT_NE(shot.evidence.find("while shooting a period-1 orbit"), std::string::npos) << shot.evidence;
  EXPECT_LE(shot.stats.attempts(), 10);
  Classification estimated;
  IntegrationStats spent;
  spent.steps = tight_budget.step_budget - 10;
  classify_by_lyapunov(system, run.section_tau.back(), run.section.back(), tight_budget, settings.classify, estimated,
                       spent);
  EXPECT_EQ(estimated.response.kind, ResponseKind::unresolved);
  EXPECT_NE(estimated.evidence.find("during the Lyapunov estimate"), std::string::npos) << estimated.evidence;
  EXPECT_EQ(estimated.stats.attempts(), 10);
}

// After an unresolved speed a continuation chain restarts from the initial state, like after a strike.
TEST(Sweep, AChainGoesOnFromTheInitialStateAfterAnUnresolvedSpeed) {
  SweepSettings settings = small_settings();
  const std::vector<double> omegas{0.30, 0.31, 0.45};
  const SpeedResult quiet = analyse_speed(RotorParams{}, ControllerGains{}, 0.45, State::Zero(), settings);
  const SpeedResult calm = analyse_speed(RotorParams{}, ControllerGains{}, 0.31, State::Zero(), settings);
  ASSERT_LT(2 * calm.stats.attempts(), quiet.stats.attempts()) << "Ω = 0.45 must cost more than Ω = 0.31";
  settings.simulation.solver.step_budget = (calm.stats.attempts() + quiet.stats.attempts()) / 2;
  const auto chains = run_sweeps(RotorParams{}, {{"pd", ControllerGains{}, Direction::down, omegas}}, settings, 1);
  const auto& speeds = chains.front().speeds;
  EXPECT_EQ(speeds[2].classification.response.kind, ResponseKind::unresolved) << speeds[2].classification.evidence;
  // Ω = 0.31 comes next in the downward chain and starts from rest: the very result analysed from rest.
  EXPECT_EQ(speeds[1].classification.response, calm.classification.response);
  ASSERT_EQ(speeds[1].section.size(), calm.section.size());
  for (std::size_t k = 0; k < calm.section.size(); ++k)
    EXPECT_TRUE((speeds[1].section[k].array() == calm.section[k].array()).all());
  EXPECT_TRUE(speeds[0].classification.response.synchronous());
}

bool same(const State& a, const State& b) { return (a.array() == b.array()).all(); }
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// One chain alone — so its confirmations and speculative shots are what the other workers take — through
// contact-free and rub period-1 (continued), the Neimark–Sacker onset (a continued orbit refused) and
// quasi-periodic speeds: every field bitwise the same on 1, 2 and 4 threads.
TEST(Sweep, OneChainIsBitwiseIdenticalOnOneTwoAndFourThreads) {
  std::vector<double> omegas;
  for (int i = 0; i < 16; ++i) omegas.push_back(0.30 + 0.011 * i);
  const std::vector<ChainSpec> chain{{"pd", ControllerGains{}, Direction::up, omegas}};
  const SweepSettings settings = small_settings();
  const ChainResult one = run_sweeps(RotorParams{}, chain, settings, 1).front();
  int continued = 0, quasi_periodic = 0;
  for (const SpeedResult& s : one.speeds) {
    continued += s.classification.evidence.rfind("continued", 0) == 0;
    quasi_periodic += s.classification.response.kind == ResponseKind::quasi_periodic;
  }
  ASSERT_GE(continued, 6) << "the chain must exercise the continued path";
  ASSERT_GE(quasi_periodic, 2) << "and the simulated one past the onset";
  for (const int threads : {2, 4}) {
    const ChainResult other = run_sweeps(RotorParams{}, chain, settings, threads).front();
    ASSERT_EQ(one.speeds.size(), other.speeds.size());
    for (std::size_t i = 0; i < one.speeds.size(); ++i) {
      const SpeedResult& a = one.speeds[i];
      const SpeedResult& b = other.speeds[i];
      SCOPED_TRACE("Ω = " + std::to_string(a.Omega) + ", " + std::to_string(threads) + " threads");
      EXPECT_EQ(a.classification.response, b.classification.response);
      EXPECT_EQ(a.classification.evidence, b.classification.evidence);
      EXPECT_TRUE(same(a.classification.lyapunov, b.classification.lyapunov));
      EXPECT_TRUE(same(a.final_state, b.final_state));
      EXPECT_TRUE(same(a.max_radius, b.max_radius));
      EXPECT_TRUE(same(a.contact_fraction, b.contact_fraction));
      EXPECT_EQ(a.transient_periods, b.transient_periods);
      EXPECT_EQ(a.stats.rhs_evaluations, b.stats.rhs_evaluations);
      ASSERT_EQ(a.section.size(), b.section.size());
      for (std::size_t k = 0; k < a.section.size(); ++k) EXPECT_TRUE(same(a.section[k], b.section[k]));
    }
  }
}

TEST(Sweep, TheCloudSettleTestEndsQuasiPeriodicTransientsWithoutChangingAClass) {
  // PD from Ω = 0.44 to 0.49, upward: the paper's quasi-periodic band (docs/numerics.md). With the cloud
  // test the transients end well before the 1,000-period cap; every class is the same as without it, and
  // the results are bitwise the same on one and two threads (the chain speculates on unsettled runs).
  // The Lyapunov estimate is the study's (200 periods, extended near the threshold): a 40-period one is
  // biased up to the threshold on a torus and would decide by the torus phase it starts from.
  std::vector<double> omegas;
  for (int i = 0; i < 6; ++i) omegas.push_back(0.44 + 0.01 * i);
  const std::vector<ChainSpec> chain{{"pd", ControllerGains{}, Direction::up, omegas}};
  SweepSettings settings = small_settings();
  settings.classify.lyapunov = LyapunovSettings{};
  settings.simulation.transient_periods = 1000;
  const ChainResult capped = run_sweeps(RotorParams{}, chain, settings, 1).front();
  settings.simulation.settle_cloud_tol = 1e-3;
  const ChainResult early = run_sweeps(RotorParams{}, chain, settings, 1).front();
  const ChainResult early_two = run_sweeps(RotorParams{}, chain, settings, 2).front();
  std::int64_t capped_cost = 0, early_cost = 0;
  int ended_early = 0;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    const SpeedResult& a = capped.speeds[i];
    const SpeedResult& b = early.speeds[i];
    SCOPED_TRACE("Ω = " + std::to_string(a.Omega));
    EXPECT_EQ(a.classification.response.kind, ResponseKind::quasi_periodic);
    EXPECT_EQ(a.classification.response, b.classification.response);
    EXPECT_EQ(a.transient_periods, 1000);
    ended_early += b.settled && b.transient_periods < 600;
    capped_cost += a.stats.rhs_evaluations;
    early_cost += b.stats.rhs_evaluations;
    const SpeedResult& c = early_two.speeds[i];
    EXPECT_EQ(b.classification.response, c.classification.response);
    EXPECT_EQ(b.transient_periods, c.transient_periods);
    EXPECT_EQ(b.stats.rhs_evaluations, c.stats.rhs_evaluations);
    ASSERT_EQ(b.section.size(), c.section.size());
    for (std::size_t k = 0; k < b.section.size(); ++k) EXPECT_TRUE(same(b.section[k], c.section[k]));
  }
  EXPECT_GE(ended_early, 5);
  EXPECT_LT(static_cast<double>(early_cost), 0.7 * static_cast<double>(capped_cost));
}

TEST(Sweep, ProgressCountsEverySpeed) {
  int last = 0, total = 0;
  run_sweeps(RotorParams{}, small_chains(), small_settings(), 2, [&](int done, int all) {
    EXPECT_EQ(done, last + 1);
    last = done;
    total = all;
  });
  EXPECT_EQ(last, 30);
  EXPECT_EQ(total, 30);
}

}  // namespace
}  // namespace whirl
