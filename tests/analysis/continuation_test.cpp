#include "analysis/continuation.hpp"

#include <gtest/gtest.h>

#include "golden.hpp"
#include "integrate/flow.hpp"

namespace whirl {
namespace {

ControllerGains tvs_gains() { return ControllerGains{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045}; }

// |Φ(P) − P|∞ of the one-period section map, from the plain flow (not the shooting that found P).
double fixed_point_residual(const ControllerGains& gains, const BranchPoint& p) {
  const RotorSystem system(RotorParams{}, gains, p.Omega);
  const FlowResult r = flow(system, 0.0, p.point, forcing_period(p.Omega), SolverSettings{}, false);
  return (r.end - p.point).cwiseAbs().maxCoeff();
}

TEST(Continuation, PdBranchRunsOnPastTheOnsetAsAnUnstableOrbit) {
  const ContinuationSettings settings;
  const PeriodOneBranch branch =
      continue_period_one(RotorParams{}, ControllerGains{}, 0.40, State(0.45, -0.1, 0.0, 0.1), 0.46, settings);
  EXPECT_EQ(branch.stop, BranchStop::reached_end);
  ASSERT_GE(branch.points.size(), 6u);
  EXPECT_DOUBLE_EQ(branch.points.front().Omega, 0.40);
  EXPECT_DOUBLE_EQ(branch.points.back().Omega, 0.46);
  int stability_changes = 0;
  for (std::size_t i = 0; i < branch.points.size(); ++i) {
    const BranchPoint& p = branch.points[i];
    EXPECT_LT(fixed_point_residual(ControllerGains{}, p), 1e-8) << "Ω = " << p.Omega;
    EXPECT_EQ(p.stable, p.max_multiplier < 1.0);
    if (i == 0) continue;
    const double step = p.Omega - branch.points[i - 1].Omega;
    EXPECT_GT(step, 0.0);
    EXPECT_LE(step, settings.max_step + 1e-12);
    if (p.stable != branch.points[i - 1].stable) ++stability_changes;
  }
  // Stable below the Neimark–Sacker point at ≈ 0.425, unstable (and drawn dashed) above it.
  EXPECT_EQ(stability_changes, 1);
  EXPECT_TRUE(branch.points.front().stable);
  EXPECT_FALSE(branch.points.back().stable);
  // The branch passes through the golden synchronous orbit at Ω = 0.42 (an independent RK4 reference).
  std::size_t i = 1;
  while (branch.points[i].Omega < 0.42) ++i;
  const BranchPoint &a = branch.points[i - 1], &b = branch.points[i];
  const State guess = a.point + (0.42 - a.Omega) / (b.Omega - a.Omega) * (b.point - a.point);
  IntegrationStats stats;
  const BranchShot at = shoot_branch_point(RotorParams{}, ControllerGains{}, 0.42, guess, settings, stats);
  ASSERT_TRUE(at.converged);
  EXPECT_LT(at.point.iterations, 4);  // the interpolated branch is already close
  EXPECT_LT((at.point.point - golden::points("pd", 0.42).front()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Continuation, WalksDownTheSameBranch) {
  const PeriodOneBranch up =
      continue_period_one(RotorParams{}, ControllerGains{}, 0.40, State(0.45, -0.1, 0.0, 0.1), 0.46);
  ASSERT_EQ(up.stop, BranchStop::reached_end);
  const PeriodOneBranch down =
      continue_period_one(RotorParams{}, ControllerGains{}, 0.46, up.points.back().point, 0.40);
  ASSERT_EQ(down.stop, BranchStop::reached_end);
  EXPECT_DOUBLE_EQ(down.points.back().Omega, 0.40);
  EXPECT_LT((down.points.back().point - up.points.front().point).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(down.points.back().stable);
}

TEST(Continuation, StopsWhereTheShootingTrajectoriesStrikeTheStator) {
  // TVS: past its Neimark–Sacker point the synchronous orbit grows until it reaches the pole face near
  // Ω ≈ 0.736 (docs/calibration.md: strikes from 0.74).
  const PeriodOneBranch branch =
      continue_period_one(RotorParams{}, tvs_gains(), 0.70, State(0.4, -0.1, 0.0, 0.1), 0.80);
  EXPECT_EQ(branch.stop, BranchStop::struck_stator);
  EXPECT_GT(branch.stop_Omega, 0.73);
  EXPECT_LT(branch.stop_Omega, 0.75);
  ASSERT_FALSE(branch.points.empty());
  EXPECT_LT(branch.points.back().Omega, branch.stop_Omega);
  EXPECT_FALSE(branch.points.back().stable);
}

TEST(Continuation, GivesTheSameBranchEveryRun) {
  auto run = [] { return continue_period_one(RotorParams{}, tvs_gains(), 0.66, State(0.3, -0.1, 0.0, 0.1), 0.70); };
  const PeriodOneBranch a = run(), b = run();
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].Omega, b.points[i].Omega);
    EXPECT_EQ(a.points[i].point, b.points[i].point);
    EXPECT_EQ(a.points[i].multipliers, b.points[i].multipliers);
  }
}

}  // namespace
}  // namespace whirl
