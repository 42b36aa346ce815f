// Solver settings and the statistics a run reports about itself.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>

namespace whirl {

enum class Method { dopri5, dop853, rk4 };

// Steps (accepted + rejected) one speed may take, shooting and Lyapunov runs included. About 30× the most
// any speed of reports/paper.toml takes (328,118: PD at Ω = 0.4366, quasi-periodic, in both sweeps), so
// that only a stiff or degenerate speed reaches it, and then becomes a result (unresolved), not a hang.
inline constexpr std::int64_t default_step_budget = 10'000'000;

// Step control of the adaptive pairs (docs/numerics.md, "Integration"): after a step with scaled error norm
// err, the next h is h · min(step_growth_limit, step_safety · err^(−1/q)) when err ≤ 1 (accepted) and
// h · max(step_shrink_limit, step_safety · err^(−1/q)) when err > 1 (rejected, retried); a non-finite trial
// is retried at h · nonfinite_step_shrink. q is the stepper's order of its error estimate (Dopri5 5, Dop853 8).
inline constexpr double step_safety = 0.9;
inline constexpr double step_growth_limit = 5.0;
inline constexpr double step_shrink_limit = 0.2;
inline constexpr double nonfinite_step_shrink = 1.0 / 8.0;

struct SolverSettings {
  Method method = Method::dop853;  // adaptive Dormand–Prince 8(5,3) or 5(4), or the fixed-step RK4 baseline
  double rtol = 1e-9;              // adaptive: relative tolerance per step (section points to ~1e-8)
  double atol = 1e-11;             // adaptive: absolute tolerance per step
  int steps_per_period = 800;      // fixed step: 2π/(Ω N); adaptive: the first trial step
  double max_step_periods = 0.25;  // adaptive: no step longer than this many forcing periods
  bool locate_events = true;       // off only to show what is lost (convergence test, benchmarks)
  // Steps (accepted + rejected) this call may take. Every entry point (run_orbit, flow, shooting,
  // Lyapunov) spends it over all its integrations and hands each what is left (with_budget_left).
  std::int64_t step_budget = default_step_budget;
};

// Filled by the hybrid integrator, accumulated over a run.
struct IntegrationStats {
  std::int64_t steps = 0;               // accepted steps, including the short ones that end on events
  std::int64_t rejected = 0;            // adaptive steps retried with a smaller h
  std::int64_t rhs_evaluations = 0;     // right-hand-side calls (a variational call counts once)
  std::int64_t events = 0;              // located branch switches: contact onset/release, coil clip points
  std::int64_t event_polish_steps = 0;  // extra steps spent landing exactly on event roots
  std::int64_t attempts() const { return steps + rejected; }  // what the step budget counts
  IntegrationStats& operator+=(const IntegrationStats& o) {
    steps += o.steps;
    rejected += o.rejected;
    rhs_evaluations += o.rhs_evaluations;
    events += o.events;
    event_polish_steps += o.event_polish_steps;
    return *this;
  }
};

// How a trajectory ended. Striking the stator and diverging are results, not errors; so is a trajectory the
// integrator could not resolve (its step budget ran out, or its step size fell to the rounding floor).
enum class Outcome { running, struck_stator, diverged, step_budget_exhausted, step_size_underflow };

inline bool unresolved(Outcome o) { return o == Outcome::step_budget_exhausted || o == Outcome::step_size_underflow; }

// The same settings with the budget left after `spent` (0 when none is: the next integration stops at once).
inline SolverSettings with_budget_left(const SolverSettings& settings, const IntegrationStats& spent) {
  SolverSettings left = settings;
  left.step_budget = std::max<std::int64_t>(0, settings.step_budget - spent.attempts());
  return left;
}

inline const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::running: return "running";
    case Outcome::struck_stator: return "struck-stator";
    case Outcome::diverged: return "diverged";
    case Outcome::step_budget_exhausted: return "step-budget-exhausted";
    case Outcome::step_size_underflow: return "step-size-underflow";
  }
  return "?";
}

inline const char* to_string(Method m) {
  switch (m) {
    case Method::dopri5: return "dopri5";
    case Method::dop853: return "dop853";
    case Method::rk4: return "rk4";
  }
  return "?";
}

}  // namespace whirl
