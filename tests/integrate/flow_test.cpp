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

}  // namespace
}  // namespace whirl
