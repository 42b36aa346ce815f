#include "integrate/flow.hpp"

#include <gtest/gtest.h>

namespace whirl {
namespace {

// The variational Jacobian of the flow through contact equals finite differences of the flow: the
// contact force is continuous at ε = 0, so no jump is needed in Φ at located events.
TEST(Flow, VariationalJacobianMatchesFiniteDifferencesThroughContact) {
  RotorParams rotor;
  ControllerGains pd;
  const RotorSystem system(rotor, pd, 0.45);
  SolverSettings settings;
  settings.rtol = 1e-12;
  settings.atol = 1e-14;
  const State start(0.45, -0.15, 0.1, 0.2);
  const double span = 3 * forcing_period(0.45);
  const FlowResult with = flow(system, 0.0, start, span, settings, true);
  ASSERT_EQ(with.outcome, Outcome::running);
  ASSERT_GT(with.stats.events, 2);
  const double h = 1e-6;
  for (int k = 0; k < 4; ++k) {
    State plus = start, minus = start;
    plus[k] += h;
    minus[k] -= h;
    const State column =
        (flow(system, 0.0, plus, span, settings, false).end - flow(system, 0.0, minus, span, settings, false).end) /
        (2 * h);
    EXPECT_LT((with.jacobian.col(k) - column).cwiseAbs().maxCoeff(), 1e-6 * (1 + column.norm())) << "column " << k;
  }
  // The state part of the extended system is the plain flow.
  EXPECT_LT((with.end - flow(system, 0.0, start, span, settings, false).end).norm(), 1e-9);
}

// With events not located, the flow must still feel the contact force: the branch is read off the state at
// every evaluation (as run_orbit does), not frozen at the start's out-of-contact branch. The two policies
// then differ only by the step error at the kinks, far below the size of the contact force's effect.
TEST(Flow, WithoutLocatedEventsFollowsThePhysicalContactBranch) {
  const RotorSystem system(RotorParams{}, ControllerGains{}, 0.45);
  SolverSettings located;
  located.rtol = 1e-11;
  located.atol = 1e-13;
  SolverSettings unlocated = located;
  unlocated.locate_events = false;
  const State start(0.45, -0.15, 0.1, 0.2);  // out of contact (r = 0.47 < c = 0.5), entering it
  ASSERT_LT(start.head<2>().norm(), RotorParams{}.clearance);
  const double span = 3 * forcing_period(0.45);
  for (bool with_jacobian : {false, true}) {
    const FlowResult reference = flow(system, 0.0, start, span, located, with_jacobian);
    const FlowResult physical = flow(system, 0.0, start, span, unlocated, with_jacobian);
    ASSERT_EQ(reference.outcome, Outcome::running);
    ASSERT_EQ(physical.outcome, Outcome::running);
    ASSERT_GT(reference.stats.events, 2) << "the span must enter and leave contact";
    EXPECT_EQ(physical.stats.events, 0);
    EXPECT_LT((physical.end - reference.end).cwiseAbs().maxCoeff(), 1e-6) << "with_jacobian " << with_jacobian;
    if (with_jacobian) {
      EXPECT_LT((physical.jacobian - reference.jacobian).cwiseAbs().maxCoeff(), 1e-4 * (1 + reference.jacobian.norm()));
    }
  }
  // A contact-free flow (the frozen start branch) ends far away: the test can tell the two apart.
  RotorParams no_bearing;
  no_bearing.Kc = 0.0;
  const FlowResult free = flow(RotorSystem(no_bearing, ControllerGains{}, 0.45), 0.0, start, span, located, false);
  EXPECT_GT((free.end - flow(system, 0.0, start, span, located, false).end).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace whirl
