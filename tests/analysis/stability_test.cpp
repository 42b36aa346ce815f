#include "analysis/stability.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "analysis/arclength.hpp"
#include "analysis/shooting.hpp"
#include "duffing.hpp"

namespace whirl {
namespace {

using test::Duffing;

constexpr double duffing_delta = 0.3, duffing_omega = 1.2;

// Independent of the library: plain fixed-step RK4 over `periods` forcing periods from (1, 0), returning the
// squared period-2 amplitude |x_{k+1} − x_k|² of the last two section points.
double brute_force_period_two_amplitude_squared(double gamma, int periods) {
  const double T = 2.0 * std::numbers::pi / duffing_omega;
  const int steps = 1000;
  const double h = T / steps;
  auto f = [&](double t, double x, double v, double& dx, double& dv) {
    dx = v;
    dv = -duffing_delta * v + x - x * x * x + gamma * std::cos(duffing_omega * t);
  };
  double x = 1.0, v = 0.0, previous = 0.0;
  for (int k = 0; k < periods; ++k) {
    previous = x;
    for (int i = 0; i < steps; ++i) {
      const double t = i * h;
      double a1, b1, a2, b2, a3, b3, a4, b4;
      f(t, x, v, a1, b1);
      f(t + h / 2, x + h / 2 * a1, v + h / 2 * b1, a2, b2);
      f(t + h / 2, x + h / 2 * a2, v + h / 2 * b2, a3, b3);
      f(t + h, x + h * a3, v + h * b3, a4, b4);
      x += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
      v += h / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
    }
  }
  return (x - previous) * (x - previous);
}

TEST(Stability, LocatesTheFirstPeriodDoublingOfTheForcedDuffingOscillator) {
  // Reference γc = 0.26558 (δ = 0.3, ω = 1.2, the in-well orbit from (1, 0)): no published value to 1e-3
  // was found, so it was computed independently — plain RK4 (1,000 steps per period), 6,000 periods at
  // γ = 0.2665 … 0.2725 in steps of 5e-4, the squared period-2 amplitude a² (linear in γ − γc past a
  // supercritical period doubling, here with slope 8.30) extrapolated to a² = 0. The literature's
  // bifurcation diagrams show period-1 at γ = 0.20 and period-2 at 0.28, consistent with it.
  const double reference = 0.26558;
  SolverSettings solver;
  solver.rtol = 1e-11;
  solver.atol = 1e-13;
  const double T = 2.0 * std::numbers::pi / duffing_omega;
  auto shoot = [&](double gamma, const Eigen::Vector2d& guess) -> std::optional<FloquetSample<Eigen::Vector2d>> {
    const auto orbit = shoot_orbit(Duffing{duffing_delta, gamma, duffing_omega}, 0.0, T, guess, 1, solver);
    if (!orbit.converged) return std::nullopt;
    return FloquetSample<Eigen::Vector2d>{gamma, orbit.points.front(), orbit.multipliers};
  };
  // A coarse natural continuation in γ from the stable in-well orbit at γ = 0.20.
  std::vector<FloquetSample<Eigen::Vector2d>> branch;
  Eigen::Vector2d guess(1.0, 0.0);
  for (double gamma = 0.20; gamma < 0.3001; gamma += 0.01) {
    const auto sample = shoot(gamma, guess);
    ASSERT_TRUE(sample.has_value()) << "γ = " << gamma;
    branch.push_back(*sample);
    guess = sample->point;
  }
  CrossingSettings crossing;
  crossing.tol = 1e-6;
  const std::vector<Bifurcation> found = locate_bifurcations(branch, shoot, crossing);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].type, BifurcationType::period_doubling);
  EXPECT_NEAR(found[0].Omega, reference, 1e-3);
  EXPECT_NEAR(found[0].multiplier.real(), -1.0, 1e-4);
  EXPECT_NEAR(found[0].angle, std::numbers::pi, 1e-4);
  EXPECT_LT(found[0].bracket, 1e-6);

  // The independent check in-line: the period-2 amplitude of plain long runs just past the crossing,
  // extrapolated to zero, lands on the located value.
  const double g1 = 0.2675, g2 = 0.2700;
  const double a1 = brute_force_period_two_amplitude_squared(g1, 3000);
  const double a2 = brute_force_period_two_amplitude_squared(g2, 3000);
  ASSERT_GT(a1, 1e-4);  // genuinely period-2 there
  const double brute = g1 - a1 * (g2 - g1) / (a2 - a1);
  EXPECT_NEAR(found[0].Omega, brute, 1e-3);
  // And just before it the long run is period-1.
  EXPECT_LT(brute_force_period_two_amplitude_squared(found[0].Omega - 5e-3, 1500), 1e-12);
}

TEST(Stability, TypesCrossingsFromTheMultipliersThatLeaveTheCircle) {
  using C = std::complex<double>;
  // A real multiplier through −1.
  const Bifurcation pd = type_crossing(1.0, {C(-0.98, 0), C(0.1, 0)}, 2.0, {C(-1.02, 0), C(0.1, 0)}, true);
  EXPECT_EQ(pd.type, BifurcationType::period_doubling);
  EXPECT_NEAR(pd.Omega, 1.5, 1e-12);
  EXPECT_NEAR(pd.multiplier.real(), -1.0, 1e-12);
  // Through +1, listed unstable side first: the crossing is still interpolated from the stable side.
  const Bifurcation fold = type_crossing(2.0, {C(1.03, 0), C(0.2, 0)}, 1.0, {C(0.99, 0), C(0.2, 0)}, false);
  EXPECT_EQ(fold.type, BifurcationType::fold);
  EXPECT_NEAR(fold.Omega, 1.25, 1e-12);
  EXPECT_FALSE(fold.losing_stability);
  // A complex pair at angle ±π/3: Neimark–Sacker with rotation number 1/6, no strong resonance.
  const C inside = std::polar(0.99, std::numbers::pi / 3), outside = std::polar(1.01, std::numbers::pi / 3);
  const Bifurcation ns = type_crossing(0.0, {std::conj(inside), inside}, 1.0, {std::conj(outside), outside}, true);
  EXPECT_EQ(ns.type, BifurcationType::neimark_sacker);
  EXPECT_NEAR(ns.rotation_number(), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(ns.angle, std::numbers::pi / 3, 1e-12);
  EXPECT_NEAR(std::abs(ns.multiplier), 1.0, 1e-12);
  EXPECT_EQ(ns.strong_resonance, 0);
  // A pair just off −1 is Neimark–Sacker next to the 1:2 resonance, not period doubling.
  const Bifurcation r2 =
      type_crossing(0.0, {C(-0.99, 0.006), C(-0.99, -0.006)}, 1.0, {C(-1.01, 0.006), C(-1.01, -0.006)}, true);
  EXPECT_EQ(r2.type, BifurcationType::neimark_sacker);
  EXPECT_EQ(r2.strong_resonance, 2);
}

ControllerGains tvs_gains() { return ControllerGains{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045}; }

// The stable synchronous orbit at Ω from a guess, as a chain would have found it.
BranchPoint synchronous_point(const ControllerGains& gains, double Omega, const State& guess) {
  IntegrationStats stats;
  const BranchShot shot = shoot_branch_point(RotorParams{}, gains, Omega, guess, ContinuationSettings{}, stats);
  EXPECT_TRUE(shot.converged);
  EXPECT_TRUE(shot.point.stable);
  return shot.point;
}

// A chain as the sweep reports it: synchronous speeds with their Newton orbits, then non-synchronous ones.
ChainResult chain_with_onset(const ControllerGains& gains, const std::vector<double>& synchronous, const State& guess,
                             const std::vector<double>& after) {
  ChainResult chain;
  chain.spec.gains = gains;
  State g = guess;
  for (double Omega : synchronous) {
    SpeedResult s;
    s.Omega = Omega;
    const BranchPoint p = synchronous_point(gains, Omega, g);
    g = p.point;
    s.classification.response = {ResponseKind::periodic, 1};
    s.classification.orbit.converged = true;
    s.classification.orbit.period = s.classification.orbit.minimal_period = 1;
    s.classification.orbit.points = {p.point};
    s.classification.orbit.multipliers = p.multipliers;
    s.classification.orbit.max_multiplier = p.max_multiplier;
    chain.speeds.push_back(s);
  }
  for (double Omega : after) {
    SpeedResult s;
    s.Omega = Omega;
    s.classification.response = {ResponseKind::quasi_periodic, 0};
    chain.speeds.push_back(s);
  }
  return chain;
}

TEST(Stability, PdPeriodOneLosesStabilityByNeimarkSackerNextToTheOneToTwoResonance) {
  // docs/calibration.md: the PD synchronous orbit loses stability at Ω ≈ 0.425 by Neimark–Sacker near μ = −1.
  const ChainResult chain =
      chain_with_onset(ControllerGains{}, {0.38, 0.39, 0.40}, State(0.45, -0.1, 0.0, 0.1), {0.43, 0.44, 0.45});
  const StabilityPass pass = stability_pass(RotorParams{}, ControllerGains{}, chain);
  ASSERT_TRUE(pass.ran);
  EXPECT_DOUBLE_EQ(pass.start_Omega, 0.40);
  EXPECT_DOUBLE_EQ(pass.end_Omega, 0.45);  // onset 0.43 + 0.1, capped at the range end
  EXPECT_EQ(pass.branch.stop, ArcStop::reached_end);
  ASSERT_EQ(pass.bifurcations.size(), 1u);
  const Bifurcation& b = pass.bifurcations.front();
  EXPECT_EQ(b.type, BifurcationType::neimark_sacker);
  EXPECT_NEAR(b.Omega, 0.425, 0.005);
  EXPECT_LT(b.bracket, 1e-4);
  EXPECT_NEAR(std::abs(b.multiplier), 1.0, 1e-4);
  EXPECT_LT(b.multiplier.real(), -0.99);
  EXPECT_GT(b.multiplier.imag(), 0.0);
  EXPECT_EQ(b.strong_resonance, 2);
  EXPECT_TRUE(b.losing_stability);
}

TEST(Stability, ArcPointsAreTheNewtonShotOrbitsAndTheLossAgreesWithNaturalContinuation) {
  const ChainResult chain =
      chain_with_onset(ControllerGains{}, {0.38, 0.39, 0.40}, State(0.45, -0.1, 0.0, 0.1), {0.43, 0.44, 0.45});
  const StabilityPass pass = stability_pass(RotorParams{}, ControllerGains{}, chain);
  ASSERT_TRUE(pass.ran);
  ASSERT_GE(pass.branch.points.size(), 4u);
  // Every few points, stable and unstable: Newton shooting at the same Ω from the arc's point stays on it.
  IntegrationStats stats;
  int unstable = 0;
  for (std::size_t i = 0; i < pass.branch.points.size(); i += 3) {
    const BranchPoint& p = pass.branch.points[i];
    const BranchShot shot = shoot_branch_point(RotorParams{}, ControllerGains{}, p.Omega, p.point, {}, stats);
    ASSERT_TRUE(shot.converged) << "Ω = " << p.Omega;
    EXPECT_LT((shot.point.point - p.point).cwiseAbs().maxCoeff(), 1e-8) << "Ω = " << p.Omega;
    EXPECT_NEAR(shot.point.max_multiplier, p.max_multiplier, 1e-6);
    unstable += !p.stable;
  }
  EXPECT_GE(unstable, 1);
  // The natural continuation in Ω over the same range crosses at the same place, to the bisection tolerance.
  const PeriodOneBranch natural =
      continue_period_one(RotorParams{}, ControllerGains{}, 0.40, chain.speeds[2].classification.orbit.points[0], 0.45);
  const auto by_steps = branch_bifurcations(RotorParams{}, ControllerGains{}, natural, {}, {}, stats);
  ASSERT_EQ(by_steps.size(), 1u);
  ASSERT_EQ(pass.bifurcations.size(), 1u);
  EXPECT_NEAR(pass.bifurcations[0].Omega, by_steps[0].Omega, 2 * CrossingSettings{}.tol);
  EXPECT_EQ(pass.bifurcations[0].type, by_steps[0].type);
}

TEST(Stability, TvsBranchTurnsBackAtARealFoldPastItsNeimarkSacker) {
  // Past the TVS Neimark–Sacker point (Ω ≈ 0.728) the unstable period-1 branch folds at Ω ≈ 0.73 and runs
  // back down, ever more unstable: where natural continuation in Ω stops unconverged, the arc turns round.
  const ChainResult chain =
      chain_with_onset(tvs_gains(), {0.66, 0.68, 0.70}, State(0.35, -0.1, 0.0, 0.1), {0.73, 0.74});
  const StabilityPass pass = stability_pass(RotorParams{}, tvs_gains(), chain);
  ASSERT_TRUE(pass.ran);
  ASSERT_EQ(pass.bifurcations.size(), 2u);
  EXPECT_EQ(pass.bifurcations[0].type, BifurcationType::neimark_sacker);
  const Bifurcation& fold = pass.bifurcations[1];
  EXPECT_EQ(fold.type, BifurcationType::fold);
  EXPECT_TRUE(fold.on_unstable_part);
  EXPECT_LT(std::abs(fold.multiplier - 1.0), 0.02);
  double highest = 0.0;
  for (const BranchPoint& p : pass.branch.points) highest = std::max(highest, p.Omega);
  EXPECT_GT(fold.Omega, pass.bifurcations[0].Omega);
  EXPECT_NEAR(fold.Omega, highest, 1e-3);
  EXPECT_LT(pass.branch.points.back().Omega, fold.Omega - 0.02);  // it came back down
  EXPECT_FALSE(pass.branch.points.back().stable);
  // Natural continuation cannot pass it: its shooting fails (strikes, from the predictions past the fold).
  const PeriodOneBranch natural =
      continue_period_one(RotorParams{}, tvs_gains(), 0.70, chain.speeds[2].classification.orbit.points[0], 0.80);
  EXPECT_NE(natural.stop, BranchStop::reached_end);
  EXPECT_NEAR(natural.stop_Omega, fold.Omega, 5e-3);
}

TEST(Stability, TvsPeriodOneLosesStabilityNearTheSweepOnset) {
  // docs/calibration.md: TVS is synchronous up to Ω ≈ 0.69–0.72 and quasi-periodic at 0.73.
  const ChainResult chain = chain_with_onset(tvs_gains(), {0.68, 0.70}, State(0.35, -0.1, 0.0, 0.1), {0.73, 0.74});
  const StabilityPass pass = stability_pass(RotorParams{}, tvs_gains(), chain);
  ASSERT_TRUE(pass.ran);
  ASSERT_GE(pass.bifurcations.size(), 1u);
  const Bifurcation& b = pass.bifurcations.front();
  EXPECT_EQ(b.type, BifurcationType::neimark_sacker);
  EXPECT_GT(b.Omega, 0.72);
  EXPECT_LT(b.Omega, 0.73);
  EXPECT_NEAR(std::abs(b.multiplier), 1.0, 1e-4);
  EXPECT_LT(b.bracket, 1e-4);
  // The quasi-periodic response just past it turns at the crossing pair's angle.
  EXPECT_GT(b.angle, 0.5);
  EXPECT_LT(b.angle, 1.5);
}

TEST(Stability, SkipsAChainWithNoStableSynchronousSpeedBeforeItsOnset) {
  ChainResult chain;
  SpeedResult s;
  s.Omega = 0.5;
  s.classification.response = {ResponseKind::struck_stator, 0};
  chain.speeds.push_back(s);
  EXPECT_FALSE(stability_pass(RotorParams{}, ControllerGains{}, chain).ran);
}

TEST(Stability, ChainMultipliersCrossingOneAreLocatedToo) {
  // Two period-1 speeds of a chain on either side of the PD crossing (the upper one an unstable orbit a
  // classifier kept for its multipliers) bracket the same Neimark–Sacker point as the branch.
  ChainResult chain = chain_with_onset(ControllerGains{}, {0.42}, State(0.5, -0.17, 0.08, 0.2), {});
  IntegrationStats stats;
  const BranchShot above =
      shoot_branch_point(RotorParams{}, ControllerGains{}, 0.43, chain.speeds[0].classification.orbit.points[0],
                         ContinuationSettings{}, stats);
  ASSERT_TRUE(above.converged);
  ASSERT_FALSE(above.point.stable);
  SpeedResult s;
  s.Omega = 0.43;
  s.classification.response = {ResponseKind::quasi_periodic, 0};
  s.classification.orbit.converged = true;
  s.classification.orbit.period = s.classification.orbit.minimal_period = 1;
  s.classification.orbit.points = {above.point.point};
  s.classification.orbit.multipliers = above.point.multipliers;
  s.classification.orbit.max_multiplier = above.point.max_multiplier;
  chain.speeds.push_back(s);
  const auto found = chain_bifurcations(RotorParams{}, chain, ContinuationSettings{}, CrossingSettings{}, stats);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].type, BifurcationType::neimark_sacker);
  EXPECT_NEAR(found[0].Omega, 0.425, 0.005);
}

}  // namespace
}  // namespace whirl
