#include "analysis/arclength.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "analysis/sweep.hpp"
#include "duffing.hpp"

namespace whirl {
namespace {

using Hardening = test::HardeningDuffing;

constexpr double hd_delta = 0.1, hd_beta = 0.1, hd_gamma = 0.3;

// Independent of the library: fixed-step RK4 over `periods` periods from (x, v), returning the largest |x|
// over the last period — the amplitude the motion has settled on.
double brute_force_amplitude(double omega, Eigen::Vector2d y, int periods) {
  const int steps = 200;
  const double h = 2.0 * std::numbers::pi / omega / steps;
  auto f = [&](double t, const Eigen::Vector2d& s) {
    return Eigen::Vector2d(s[1],
                           -hd_delta * s[1] - s[0] - hd_beta * s[0] * s[0] * s[0] + hd_gamma * std::cos(omega * t));
  };
  double amplitude = 0.0;
  for (int k = 0; k < periods; ++k) {
    for (int i = 0; i < steps; ++i) {
      const double t = (k * steps + i) * h;
      const Eigen::Vector2d a = f(t, y), b = f(t + h / 2, y + h / 2 * a), c = f(t + h / 2, y + h / 2 * b),
                            d = f(t + h, y + h * c);
      y += h / 6 * (a + 2 * b + 2 * c + d);
      if (k == periods - 1) amplitude = std::max(amplitude, std::abs(y[0]));
    }
  }
  return amplitude;
}

SolverSettings tight_solver() {
  SolverSettings solver;
  solver.rtol = 1e-11;
  solver.atol = 1e-13;
  return solver;
}

TEST(Arclength, FollowsTheHardeningDuffingSCurveThroughBothFolds) {
  const auto make = [](double omega) { return Hardening{hd_delta, hd_beta, hd_gamma, omega}; };
  const auto period = [](double omega) { return 2.0 * std::numbers::pi / omega; };
  const ArcBranch<2> branch =
      continue_arclength(make, period, 0.8, Eigen::Vector2d(0.8, 0.0), 1, true, 0.7, 1.6, tight_solver());
  ASSERT_EQ(branch.stop, ArcStop::reached_end);
  ASSERT_EQ(branch.events.size(), 2u);
  const ArcEvent<2>& upper = branch.events[0];
  const ArcEvent<2>& lower = branch.events[1];
  EXPECT_EQ(upper.type, BifurcationType::fold);
  EXPECT_EQ(lower.type, BifurcationType::fold);
  EXPECT_LT(lower.p, upper.p);
  EXPECT_LT(upper.bracket, 1e-4);
  // A fold is where a real multiplier passes through +1.
  EXPECT_NEAR(upper.multiplier.real(), 1.0, 2e-3);
  EXPECT_NEAR(lower.multiplier.real(), 1.0, 2e-3);
  // Stable, then unstable on the middle branch between the folds, then stable again.
  int changes = 0;
  for (std::size_t i = 1; i < branch.points.size(); ++i)
    changes += branch.points[i].stable != branch.points[i - 1].stable;
  EXPECT_EQ(changes, 2);
  EXPECT_TRUE(branch.points.front().stable);
  EXPECT_TRUE(branch.points.back().stable);
  EXPECT_LT(branch.points.front().p, 0.8 + 1e-12);
  EXPECT_GT(branch.points.back().p, 1.55);

  // Brute-force jump brackets, by plain RK4 runs from the fold points: just below the upper fold the
  // large-amplitude orbit persists; just above it the motion falls to the small one. Likewise the small
  // orbit persists just above the lower fold and jumps up just below it.
  // The folds (ω ≈ 1.2131 and 1.1520 with these parameters) are within ±1e-3 of the jumps.
  const double high = brute_force_amplitude(upper.p - 1e-3, upper.x, 3000);
  const double fallen = brute_force_amplitude(upper.p + 1e-3, upper.x, 3000);
  EXPECT_GT(high, 1.5 * fallen) << "ω = " << upper.p << ": " << high << " vs " << fallen;
  const double low = brute_force_amplitude(lower.p + 1e-3, lower.x, 3000);
  const double risen = brute_force_amplitude(lower.p - 1e-3, lower.x, 3000);
  EXPECT_GT(risen, 1.5 * low) << "ω = " << lower.p << ": " << risen << " vs " << low;
}

// |μ|max = 1 along the S-curve exactly at its folds: the crossings, bisected along the chords, bracket the
// fold points the tangent test found, and the multiplier that crosses is real and through +1.
TEST(Arclength, StabilityCrossingsOfTheHardeningDuffingAreItsFolds) {
  const auto make = [](double omega) { return Hardening{hd_delta, hd_beta, hd_gamma, omega}; };
  const auto period = [](double omega) { return 2.0 * std::numbers::pi / omega; };
  const ArclengthSettings settings;
  const ArcBranch<2> branch =
      continue_arclength(make, period, 0.8, Eigen::Vector2d(0.8, 0.0), 1, true, 0.7, 1.6, tight_solver(), settings);
  ASSERT_EQ(branch.events.size(), 2u);
  IntegrationStats stats;
  const auto crossings = stability_crossings(make, period, branch, 1e-6, tight_solver(), settings, stats);
  ASSERT_EQ(crossings.size(), 2u);
  EXPECT_GT(stats.rhs_evaluations, 0);
  for (std::size_t k = 0; k < 2; ++k) {
    const ArcCrossing<2>& c = crossings[k];
    EXPECT_NE(c.before.stable, c.after.stable);
    EXPECT_LT(std::abs(c.after.p - c.before.p), 1e-6);
    EXPECT_NEAR(c.before.p, branch.events[k].p, 1e-4);  // the fold's own bracket
    EXPECT_EQ(c.segment, branch.events[k].segment);
    const auto& crossing = c.before.stable ? c.after.multipliers.front() : c.before.multipliers.front();
    EXPECT_NEAR(crossing.real(), 1.0, 1e-3);
    EXPECT_EQ(crossing.imag(), 0.0);
  }
  EXPECT_TRUE(crossings[0].before.stable);  // loses at the upper fold, regains at the lower
  EXPECT_FALSE(crossings[1].before.stable);
}

// The double-well Duffing oscillator's first period doubling in γ (δ = 0.3, ω = 1.2): γc = 0.26558 and the
// period-2 amplitude a² ≈ 8.30 (γ − γc) past it, both computed independently (tests/analysis/stability_test.cpp).
TEST(Arclength, LocatesTheDuffingPeriodDoublingAndSwitchesOntoTheDoubledBranch) {
  constexpr double delta = 0.3, omega = 1.2, reference = 0.26558, slope = 8.30;
  const auto make = [](double gamma) { return test::Duffing{delta, gamma, omega}; };
  const auto period = [](double) { return 2.0 * std::numbers::pi / omega; };
  ArclengthSettings settings;
  settings.locate_tol = 1e-6;
  settings.max_step = 0.01;
  const SolverSettings solver = tight_solver();
  const ArcBranch<2> single =
      continue_arclength(make, period, 0.20, Eigen::Vector2d(1.0, 0.0), 1, true, 0.15, 0.28, solver, settings);
  ASSERT_EQ(single.events.size(), 1u);
  const ArcEvent<2>& doubling = single.events.front();
  EXPECT_EQ(doubling.type, BifurcationType::period_doubling);
  EXPECT_NEAR(doubling.p, reference, 1e-3);
  EXPECT_NEAR(doubling.multiplier.real(), -1.0, 1e-4);
  EXPECT_FALSE(single.points.back().stable);
  // The loss of stability is the same point, a real multiplier through −1.
  IntegrationStats stats;
  const auto crossings = stability_crossings(make, period, single, 1e-7, solver, settings, stats);
  ASSERT_EQ(crossings.size(), 1u);
  EXPECT_NEAR(crossings[0].after.p, doubling.p, 2e-6);
  EXPECT_NEAR(crossings[0].after.multipliers.front().real(), -1.0, 1e-4);

  settings.switch_step = 0.02;
  const ArcBranch<2> doubled = switch_to_doubled(make, period, doubling, 1, 1.0, 0.15, 0.28, solver, settings);
  ASSERT_GE(doubled.points.size(), 3u) << to_string(doubled.stop);
  EXPECT_EQ(doubled.period, 2);
  int checked = 0;
  for (const ArcPoint<2>& point : doubled.points) {
    if (point.p < doubling.p + 1e-3 || point.p > doubling.p + 6e-3) continue;
    const auto end = flow(make(point.p), 0.0, point.x, period(point.p), solver, period(point.p), false).end;
    const double a2 = (end - point.x).squaredNorm() > 0 ? (end[0] - point.x[0]) * (end[0] - point.x[0]) : 0.0;
    EXPECT_NEAR(a2, slope * (point.p - doubling.p), 0.25 * slope * (point.p - doubling.p)) << "γ = " << point.p;
    EXPECT_TRUE(point.stable) << "supercritical: the doubled orbit is the stable one, γ = " << point.p;
    ++checked;
  }
  EXPECT_GE(checked, 1);
}

// The rotor (PD, the paper's gains): the arclength branch is the period-1 orbit Newton shooting finds at the
// same speed, and it stays on it past the Neimark–Sacker point (Ω ≈ 0.425), where it turns unstable with a
// complex pair, neither a fold nor a period doubling.
TEST(Arclength, FollowsTheRotorsPeriodOneOrbitPastItsLossOfStability) {
  SweepSettings settings;
  settings.simulation.section_points = 16;
  const SpeedResult start = analyse_speed(RotorParams{}, ControllerGains{}, 0.40, State::Zero(), settings);
  ASSERT_TRUE(anchor_of(start).has_value()) << start.classification.evidence;
  ArclengthSettings arc;
  arc.max_step = 0.01;
  const SolverSettings solver;
  const RotorArcBranch branch = continue_rotor_branch(RotorParams{}, ControllerGains{}, 0.40, start.final_state, 1,
                                                      true, 0.35, 0.44, solver, arc);
  ASSERT_EQ(branch.stop, ArcStop::reached_end);
  EXPECT_TRUE(branch.events.empty());
  ASSERT_GE(branch.points.size(), 3u);
  EXPECT_TRUE(branch.points.front().stable);
  EXPECT_FALSE(branch.points.back().stable);
  EXPECT_GT(branch.points.back().p, 0.43);
  EXPECT_GT(std::abs(branch.points.back().multipliers.front().imag()), 1e-3);
  for (const auto& point : {branch.points[1], branch.points.back()}) {
    const RotorSystem system(RotorParams{}, ControllerGains{}, point.p);
    const PeriodicOrbit shot = shoot_periodic_orbit(system, 0.0, point.x, 1, solver);
    ASSERT_TRUE(shot.converged);
    EXPECT_LT((shot.points.front() - point.x).cwiseAbs().maxCoeff(), 1e-8) << "Ω = " << point.p;
    EXPECT_NEAR(shot.max_multiplier, point.max_multiplier, 1e-6);
  }
}

}  // namespace
}  // namespace whirl
