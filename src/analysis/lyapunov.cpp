#include "analysis/lyapunov.hpp"

#include <cmath>

#include "integrate/flow.hpp"

namespace whirl {

LyapunovEstimate largest_lyapunov(const RotorSystem& system, double tau0, const State& start,
                                  const SolverSettings& solver, const LyapunovSettings& settings, double threshold) {
  const double period = forcing_period(system.Omega());
  IntegrationStats stats;
  Outcome stop = Outcome::running;
  double stop_tau = 0.0;
  auto advance = [&](int k, const State& from, State& to) {
    const FlowResult step = flow(system, tau0 + k * period, from, period, with_budget_left(solver, stats), false);
    stats += step.stats;
    to = step.end;
    if (step.outcome != Outcome::running) {
      stop = step.outcome;
      stop_tau = step.end_tau;
    }
    return step.outcome == Outcome::running;
  };
  // A fixed, generic direction: deterministic, with a component along every state coordinate.
  LyapunovEstimate estimate = benettin(advance, start, State(0.5, -0.3, 0.7, 0.4), period, settings, threshold);
  estimate.stats = stats;
  estimate.outcome = stop;
  estimate.end_tau = stop_tau;
  return estimate;
}

}  // namespace whirl
