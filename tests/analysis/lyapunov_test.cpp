#include "analysis/lyapunov.hpp"

#include <array>
#include <cmath>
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

}  // namespace
}  // namespace whirl
