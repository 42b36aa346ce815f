#include "pipeline/strike_trace.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/sweep.hpp"

namespace whirl {
namespace {

// The paper's PD gains at its detail speed Ω = 0.55: from rest the rotor reaches the pole face within a
// few forcing periods (calibrated set, docs/calibration.md).
TEST(StrikeTrace, FollowsTheSameRunUpToTheStrike) {
  RotorParams rotor;
  rotor.U = 0.2, rotor.Kc = 0.2, rotor.mu = 0.3, rotor.clearance = 0.5, rotor.alpha = 0.15, rotor.W = 0.0;
  ControllerGains pd;
  pd.kind = ControllerKind::pd, pd.p = 1.255, pd.d = 0.045;
  SweepSettings settings;
  settings.simulation.transient_periods = 300;
  settings.simulation.section_points = 32;
  settings.simulation.solver.rtol = 1e-8;
  settings.simulation.solver.atol = 1e-10;
  const SpeedResult run = analyse_speed(rotor, pd, 0.55, State::Zero(), settings);
  ASSERT_EQ(run.classification.response.kind, ResponseKind::struck_stator);
  const auto trace = trace_to_strike(rotor, pd, 0.55, settings.simulation, run.end_tau);
  ASSERT_TRUE(trace.has_value());
  EXPECT_DOUBLE_EQ(trace->strike_tau, run.end_tau);
  EXPECT_EQ(trace->periods_skipped, 0);
  ASSERT_GT(trace->states.size(), 10u);
  EXPECT_DOUBLE_EQ(trace->tau.front(), 0.0);
  EXPECT_EQ(trace->states.front(), State::Zero());
  // The last sample lies just before the strike: below the strike test, and close to it.
  const State& last = trace->states.back();
  const double reach = std::max(std::abs(last[0]), std::abs(last[1]));
  EXPECT_LT(reach, 0.98);
  EXPECT_GT(reach, 0.85);
  EXPECT_LE(trace->tau.back(), run.end_tau);
  EXPECT_GT(trace->tau.back(), run.end_tau - 2.0 * std::acos(-1.0) / 0.55 / 256 * 1.01);
}

TEST(StrikeTrace, NoneWhenTheRunDoesNotStrike) {
  RotorParams rotor;
  ControllerGains pd;
  pd.kind = ControllerKind::pd, pd.p = 1.8, pd.d = 0.045;
  SimulationSettings s;
  s.section_points = 4;
  EXPECT_FALSE(trace_to_strike(rotor, pd, 0.2, s, 30.0).has_value());
  EXPECT_FALSE(trace_to_strike(rotor, pd, 0.2, s, std::nan("")).has_value());
}

}  // namespace
}  // namespace whirl
