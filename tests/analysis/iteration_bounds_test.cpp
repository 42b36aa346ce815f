// Every loop that refines, bisects or iterates stops on its named bound with a clear result when asked for
// the impossible (a tolerance of 0, a minimum step of 0), instead of hanging: the bisections stop at adjacent
// doubles (base/bisection.hpp), the continuation when its step no longer moves Ω, the Illinois root finder
// when its bracket cannot shrink. Each case below looped forever before those checks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/arclength.hpp"
#include "analysis/continuation.hpp"
#include "analysis/mathieu.hpp"
#include "analysis/onset.hpp"
#include "base/bisection.hpp"
#include "duffing.hpp"
#include "integrate/illinois.hpp"

namespace whirl {
namespace {

TEST(IterationBounds, HalvingStopsAtAdjacentDoublesOrTheNamedBound) {
  double lo = 0.3, hi = 0.7;
  int halvings = 0;
  for (; keep_halving(lo, hi, 0.0, halvings); ++halvings) (0.5 * (lo + hi) < 0.5 ? lo : hi) = 0.5 * (lo + hi);
  EXPECT_LE(halvings, max_halvings);
  EXPECT_EQ(std::nextafter(lo, 1.0), hi);  // the narrowest bracket there is, around 0.5
  EXPECT_LE(lo, 0.5);
  EXPECT_GE(hi, 0.5);
  EXPECT_FALSE(keep_halving(0.0, 1.0, 0.0, max_halvings));
}

TEST(IterationBounds, MathieuLimitWithAZeroToleranceEndsAtTheSameLimit) {
  RotorParams rotor;
  rotor.alpha = 0.15;
  const ControllerGains g{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045};
  const double tongue = 2 * std::sqrt(linear_stiffness(rotor, g.P1));
  const std::optional<double> coarse = critical_P2(rotor, g, tongue, 0.5, 1e-10);
  const std::optional<double> exact = critical_P2(rotor, g, tongue, 0.5, 0.0);
  ASSERT_TRUE(coarse && exact);
  EXPECT_NEAR(*exact, *coarse, 1e-10);
}

TEST(IterationBounds, ArclengthEventsAndCrossingsWithAZeroToleranceEnd) {
  const auto make = [](double omega) { return test::HardeningDuffing{0.1, 0.1, 0.3, omega}; };
  const auto period = [](double omega) { return 2.0 * std::numbers::pi / omega; };
  SolverSettings solver;
  solver.rtol = 1e-11;
  solver.atol = 1e-13;
  ArclengthSettings settings;
  settings.locate_tol = 0.0;
  const ArcBranch<2> branch =
      continue_arclength(make, period, 0.8, Eigen::Vector2d(0.8, 0.0), 1, true, 0.7, 1.6, solver, settings);
  ASSERT_EQ(branch.events.size(), 2u);  // the two folds, each bracketed as far as it goes
  for (const ArcEvent<2>& e : branch.events) EXPECT_LT(e.bracket, 1e-6);
  IntegrationStats stats;
  const auto crossings = stability_crossings(make, period, branch, 0.0, solver, settings, stats);
  ASSERT_EQ(crossings.size(), 2u);
  for (const auto& c : crossings) {
    EXPECT_NE(c.before.stable, c.after.stable);
    EXPECT_LE(c.steps, max_halvings);
  }
}

TEST(IterationBounds, ContinuationWithAZeroMinimumStepStopsWhereTheOrbitStrikes) {
  ContinuationSettings settings;
  settings.min_step = 0.0;  // halving alone never ends: the step must stop moving Ω
  const PeriodOneBranch branch =
      continue_period_one(RotorParams{}, ControllerGains{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045}, 0.70,
                          State(0.4, -0.1, 0.0, 0.1), 0.80, settings);
  EXPECT_NE(branch.stop, BranchStop::reached_end);  // a clear stop where the orbit reaches the pole face
  EXPECT_GT(branch.stop_Omega, 0.73);
  EXPECT_LT(branch.stop_Omega, 0.75);
}

TEST(IterationBounds, IllinoisStopsWhenItsBracketCannotShrink) {
  int calls = 0;
  const auto value = [&](double x) {
    ++calls;
    return x - 1.0 / 3.0;
  };
  const double root =
      illinois_root(0.0, 1.0, value(0.0), value(1.0), 0.0, 100000, value, [](double v) { return v >= 0.0; });
  EXPECT_GE(root, 1.0 / 3.0);
  EXPECT_EQ(std::nextafter(root, 0.0) < 1.0 / 3.0, true);  // adjacent to the root
  EXPECT_LT(calls, 2000);                                  // not the 100000 it was allowed
}

}  // namespace
}  // namespace whirl
