// Solver settings and the statistics a run reports about itself.
#pragma once

#include <cstdint>
#include <string>

namespace whirl {

enum class Method { dopri5, rk4 };

struct SolverSettings {
  Method method = Method::dopri5;  // adaptive Dormand–Prince 5(4), or the fixed-step RK4 baseline
  double rtol = 1e-9;              // adaptive: relative tolerance per step (section points to ~1e-8)
  double atol = 1e-11;             // adaptive: absolute tolerance per step
  int steps_per_period = 800;      // fixed step: 2π/(Ω N); adaptive: the first trial step
  double max_step_periods = 0.25;  // adaptive: no step longer than this many forcing periods
  bool locate_events = true;       // off only to show what is lost (convergence test, benchmarks)
};

// Filled by the hybrid integrator, accumulated over a run.
struct IntegrationStats {
  std::int64_t steps = 0;             // accepted steps, including the short ones that end on events
  std::int64_t rejected = 0;          // adaptive steps retried with a smaller h
  std::int64_t rhs_evaluations = 0;   // right-hand-side calls (a variational call counts once)
  std::int64_t events = 0;            // located branch switches: contact onset/release, coil clip points
  std::int64_t event_polish_steps = 0;  // extra steps spent landing exactly on event roots
  IntegrationStats& operator+=(const IntegrationStats& o) {
    steps += o.steps;
    rejected += o.rejected;
    rhs_evaluations += o.rhs_evaluations;
    events += o.events;
    event_polish_steps += o.event_polish_steps;
    return *this;
  }
};

// How a trajectory ended. Striking the stator and diverging are results, not errors.
enum class Outcome { running, struck_stator, diverged };

inline const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::running: return "running";
    case Outcome::struck_stator: return "struck-stator";
    case Outcome::diverged: return "diverged";
  }
  return "?";
}

inline const char* to_string(Method m) { return m == Method::dopri5 ? "dopri5" : "rk4"; }

}  // namespace whirl
