#include "analysis/lyapunov.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "duffing.hpp"

#include "analysis/sweep.hpp"
#include "integrate/dopri5.hpp"
#include "integrate/hybrid_integrator.hpp"

namespace whirl {
namespace {

using test::Duffing;

LyapunovEstimate duffing_exponent(double gamma) {
  const Duffing system{0.3, gamma, 1.2};
  const double period = 2 * std::numbers::pi / system.omega;
  SolverSettings solver;
  auto advance = [&](int k, const Eigen::Vector2d& from, Eigen::Vector2d& to) {
    HybridIntegrator<Duffing, Dopri5<Duffing>> integrator(system, k * period, from, solver, period);
    integrator.advance_to((k + 1) * period);
    to = integrator.y();
    return true;
  };
  // Start on the attractor: discard a transient first.
  Eigen::Vector2d start(1.0, 0.0);
  for (int k = 0; k < 200; ++k) advance(k, start, start);
  LyapunovSettings settings;
  settings.periods = 400;
  return benettin(advance, start, Eigen::Vector2d(0.6, -0.8), period, settings);
}

TEST(Lyapunov, PositiveOnTheChaoticForcedDuffingOscillator) {
  // δ = 0.3, γ = 0.5, ω = 1.2: the strange attractor of Guckenheimer & Holmes §2.2 (largest exponent
  // ≈ 0.1–0.15 per unit time in the literature).
  const LyapunovEstimate e = duffing_exponent(0.5);
  EXPECT_GT(e.per_tau, 0.05);
  EXPECT_LT(e.per_tau, 0.3);
}

TEST(Lyapunov, NegativeOnThePeriodicForcedDuffingOscillator) {
  // γ = 0.2: a period-1 orbit inside one well.
  EXPECT_LT(duffing_exponent(0.2).per_tau, -0.01);
}

TEST(Lyapunov, SettledPeriodOneRotorGivesTheLogOfItsLargestMultiplier) {
  // PD at Ω = 0.35: the map's exponent is ln|μ|max = ln 0.662251 (Newton-refined multipliers).
  SweepSettings settings;
  settings.simulation.section_points = 16;
  const SpeedResult r = analyse_speed(RotorParams{}, ControllerGains{}, 0.35, State::Zero(), settings);
  const RotorSystem system(RotorParams{}, ControllerGains{}, 0.35);
  LyapunovSettings lyapunov;
  lyapunov.periods = 100;
  const LyapunovEstimate e =
      largest_lyapunov(system, 0.0, r.classification.orbit.points.front(), settings.simulation.solver, lyapunov);
  EXPECT_LT(e.per_tau, 0.0);
  EXPECT_NEAR(e.per_period, std::log(r.classification.orbit.max_multiplier), 0.02);
}

// A shear x' = x + s·y, y' = y is neutral (exponent 0), but its stretching grows like log N, so the finite-time
// estimate is ≈ ln(N·s)/N: with s = 0.1 about 0.015 at N = 200, inside the band around a threshold of 0.01.
TEST(Lyapunov, AnUndecidedEstimateIsAveragedOnUntilItLeavesTheBand) {
  auto shear = [](int, const Eigen::Vector2d& from, Eigen::Vector2d& to) {
    to = Eigen::Vector2d(from[0] + 0.1 * from[1], from[1]);
    return true;
  };
  const Eigen::Vector2d start(0.0, 0.0), direction(0.6, -0.8);
  const LyapunovSettings settings;  // 200 periods, up to 1,600
  const LyapunovEstimate plain = benettin(shear, start, direction, 1.0, settings);
  EXPECT_EQ(plain.periods, 200);
  EXPECT_GT(plain.per_period, 0.01);  // the 200-period bias alone calls the shear chaotic
  const LyapunovEstimate extended = benettin(shear, start, direction, 1.0, settings, 0.01);
  // ln(160)/1600 ≈ 0.0032 < 0.005 ends it at 1,600 periods; ln(80)/800 ≈ 0.0055 was still undecided.
  EXPECT_EQ(extended.periods, 1600);
  EXPECT_LT(extended.per_period, 0.005);
  EXPECT_GT(extended.per_period, 0.0);
}

TEST(Lyapunov, ADecidedEstimateIsTheSameWithOrWithoutAThreshold) {
  // Chaotic Duffing: far above a threshold of 0.01 per period, so nothing is extended.
  const LyapunovEstimate e = duffing_exponent(0.5);
  EXPECT_EQ(e.periods, 400);
  EXPECT_FALSE(undecided_against(e.per_period, 0.01));
  EXPECT_TRUE(undecided_against(0.006, 0.01));
  EXPECT_FALSE(undecided_against(0.004, 0.01));
  EXPECT_FALSE(undecided_against(0.006, std::numeric_limits<double>::quiet_NaN()));
}

// PD at Ω = 0.4956 on its torus (the last section point of the paper's upward sweep, dopri5 at 1e-9): over
// 200 periods the estimate is 0.0132 per period, above the chaos threshold; over 400, 800, 1,600 and 3,200
// periods it falls as 1/N (0.0064, 0.0025, 0.0015, 0.0008), at 1e-9 with dopri5 and at 1e-12 with dop853
// alike: a torus, not chaos.
TEST(Lyapunov, ATorusWhose200PeriodEstimateIsAboveTheThresholdIsQuasiPeriodic) {
  const double Omega = 0.49559559559559563;
  const RotorSystem system(RotorParams{}, ControllerGains{}, Omega);
  const State start(0.37965578995866617, -0.15183552059090752, 0.23594469667505033, 0.34661029798363024);
  const SolverSettings solver;
  const LyapunovSettings settings;
  const LyapunovEstimate plain = largest_lyapunov(system, 0.0, start, solver, settings);
  EXPECT_EQ(plain.periods, 200);
  EXPECT_NEAR(plain.per_period, 0.0132, 0.0005);
  const LyapunovEstimate extended = largest_lyapunov(system, 0.0, start, solver, settings, 0.01);
  EXPECT_EQ(extended.periods, 800);
  EXPECT_NEAR(extended.per_period, 0.0025, 0.0003);
}

}  // namespace
}  // namespace whirl
