#include "analysis/speed_continuation.hpp"

#include <set>

#include <gtest/gtest.h>

#include "analysis/classify.hpp"
#include "golden.hpp"

namespace whirl {
namespace {

SweepSettings settings_with(bool continue_periodic, int section_points = 32) {
  SweepSettings settings;
  settings.simulation.section_points = section_points;
  settings.continue_periodic = continue_periodic;
  return settings;
}

bool continued(const SpeedResult& speed) { return speed.classification.evidence.rfind("continued", 0) == 0; }

TEST(SpeedContinuation, SecantPredictionIsExactOnAStraightBranch) {
  const State a(0.1, 0.2, -0.3, 0.4), slope(1.0, -2.0, 0.5, 3.0);
  const std::vector<PeriodicAnchor> anchors{{0.30, a, 1}, {0.31, a + 0.01 * slope, 1}};
  const State predicted = predict_orbit_point(anchors, 0.325);
  EXPECT_LT((predicted - (a + 0.025 * slope)).cwiseAbs().maxCoeff(), 1e-14);
  // One anchor, or two of different periods: the last point is the guess.
  EXPECT_EQ(predict_orbit_point({anchors.back()}, 0.325), anchors.back().point);
  const std::vector<PeriodicAnchor> mixed{{0.30, a, 2}, {0.31, a + 0.01 * slope, 1}};
  EXPECT_EQ(predict_orbit_point(mixed, 0.325), mixed.back().point);
}

// The accepted point is the attractor the simulation finds from the same previous state, contact-free and
// on the rub branch (where the multipliers approach −1 and the simulation needs its whole transient).
TEST(SpeedContinuation, AcceptedOrbitEqualsTheSimulatedAttractorToOneInAMillion) {
  for (const double base : {0.30, 0.405}) {
    const double step = 0.0019;
    const SweepSettings simulate = settings_with(false), shortcut = settings_with(true);
    const SpeedResult first = analyse_speed(RotorParams{}, ControllerGains{}, base, State::Zero(), simulate);
    const SpeedResult second =
        analyse_speed(RotorParams{}, ControllerGains{}, base + step, first.final_state, simulate);
    ASSERT_TRUE(anchor_of(first) && anchor_of(second)) << second.classification.evidence;
    const std::vector<PeriodicAnchor> anchors{*anchor_of(first), *anchor_of(second)};
    const double Omega = base + 2 * step;
    IntegrationStats spent;
    const auto accepted =
        continue_periodic_speed(RotorParams{}, ControllerGains{}, Omega, second.final_state, anchors, shortcut, spent);
    ASSERT_TRUE(accepted.has_value()) << "Ω = " << Omega;
    const SpeedResult simulated = analyse_speed(RotorParams{}, ControllerGains{}, Omega, second.final_state, simulate);
    EXPECT_EQ(accepted->classification.response, simulated.classification.response);
    EXPECT_EQ(accepted->classification.response.label(), "period-1");
    EXPECT_LT((accepted->final_state - simulated.final_state).cwiseAbs().maxCoeff(), 1e-6) << "Ω = " << Omega;
    // Its section points are the orbit's, as many as the simulation records, and match the simulated ones.
    ASSERT_EQ(accepted->section.size(), simulated.section.size());
    EXPECT_LT((accepted->section.back() - simulated.section.back()).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_NEAR(accepted->max_radius, simulated.max_radius, 1e-6);
    EXPECT_NEAR(accepted->contact_fraction, simulated.contact_fraction, 1e-3);
    // And it costs a fraction of the simulation.
    EXPECT_LT(accepted->stats.rhs_evaluations, simulated.stats.rhs_evaluations / 3) << "Ω = " << Omega;
  }
}

// Past the Neimark–Sacker point (Ω ≈ 0.425) Newton still converges on the period-1 orbit, but it is
// unstable: the shortcut must refuse it and leave the speed to the simulation.
TEST(SpeedContinuation, RefusesAnOrbitThatHasLostStability) {
  const SweepSettings settings = settings_with(true);
  const SpeedResult below =
      analyse_speed(RotorParams{}, ControllerGains{}, 0.42, State::Zero(), settings_with(false, 128));
  ASSERT_TRUE(anchor_of(below).has_value()) << below.classification.evidence;
  IntegrationStats spent;
  const auto refused = continue_periodic_speed(RotorParams{}, ControllerGains{}, 0.44, below.final_state,
                                               {*anchor_of(below)}, settings, spent);
  EXPECT_FALSE(refused.has_value());
  EXPECT_GT(spent.rhs_evaluations, 0);
}

// A chain through period-1 (contact-free and rub), quasi-periodic, period-5 and struck speeds: the same
// classes with the shortcut as with every speed simulated, at a fraction of the cost.
TEST(SpeedContinuation, ChainClassesMatchTheSimulatedChainAcrossEveryRegime) {
  std::vector<double> omegas;
  for (double Omega = 0.36; Omega < 0.5251; Omega += 0.0075) omegas.push_back(Omega);
  const std::vector<ChainSpec> chains{{"pd", ControllerGains{}, Direction::up, omegas}};
  SweepSettings simulate = settings_with(false), shortcut = settings_with(true);
  for (SweepSettings* s : {&simulate, &shortcut}) s->classify.lyapunov.periods = 60;
  const ChainResult a = run_sweeps(RotorParams{}, chains, simulate, 2).front();
  const ChainResult b = run_sweeps(RotorParams{}, chains, shortcut, 2).front();
  IntegrationStats cost_a, cost_b;
  int accepted = 0;
  std::set<std::string> classes;
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    EXPECT_EQ(a.speeds[i].classification.response.label(), b.speeds[i].classification.response.label())
        << "Ω = " << omegas[i] << ": " << a.speeds[i].classification.evidence << " | "
        << b.speeds[i].classification.evidence;
    classes.insert(a.speeds[i].classification.response.label());
    accepted += continued(b.speeds[i]);
    cost_a += a.speeds[i].stats;
    cost_b += b.speeds[i].stats;
  }
  EXPECT_TRUE(classes.count("period-1") && classes.count("quasi-periodic") && classes.count("struck-stator"))
      << "the range must cover the regimes";
  EXPECT_GE(accepted, 6);
  EXPECT_LT(cost_b.rhs_evaluations, cost_a.rhs_evaluations);
}

}  // namespace
}  // namespace whirl
