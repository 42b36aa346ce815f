// Before a run starts: how much integration and memory it needs, from the study alone, so that a run that
// cannot finish (or would exhaust memory) is refused as bad input with its estimate instead of running
// for days or meeting the OOM killer. The estimate is an upper bound in the worst case (every speed runs
// its full transient cap), in forcing periods weighted by how long a period is at each speed.
#pragma once

#include <string>
#include <vector>

#include "integrate/solver.hpp"
#include "study/study.hpp"

namespace whirl {

// One stage's share of an estimate (the report's sweeps, maps, census, run-ups, …).
struct StageEstimate {
  std::string stage;
  double periods = 0.0;       // forcing periods, worst case
  double core_seconds = 0.0;  // at the stepper's cost per period
};

struct WorkEstimate {
  double periods = 0.0;               // forcing periods integrated, worst case (transient caps reached)
  double work = 0.0;                  // the same, each weighted by max(1, 1/Ω) (a slow speed's period is long)
  double bytes = 0.0;                 // results held in memory (section points, time series)
  double core_seconds = 0.0;          // work × the stepper's cost of a period at the study's tolerance
  std::vector<StageEstimate> stages;  // estimate_report: each stage's share of periods and core_seconds
};

// The cost of one forcing period near Ω = 1 on one core with the study's stepper and tolerance, in seconds:
// right-hand-side evaluations per period (DOPRI5: 6 a step, DOP853: 12, steps ∝ tolerance^(−1/5) and
// ^(−1/8) from the counts at the reference tolerance 1e-9; RK4: 4 × simulation.steps_per_period) times the
// cost of an evaluation with contact events. The constants are calibrated in docs/numerics.md ("Work
// estimate") and checked against measured time by tests/bench/estimate_bench.sh.
double seconds_per_period(const SolverSettings& solver);
// Refused: a run whose worst case needs more than a day on the cores it has, or more than half the memory.
inline constexpr double max_wall_seconds = 24 * 3600.0;

// `whirl report`: sweeps (with onset bisection), detail speeds, the cascade, the Mathieu chart, the maps, the
// attractor census, the run-ups and the drop; `stages` lists each.
WorkEstimate estimate_report(const Study& study);
// `whirl sweep` over `omegas` in `chains` directions (with onset bisection).
WorkEstimate estimate_sweep(const Study& study, const std::vector<double>& omegas, int chains);
// `whirl orbit` at one speed.
WorkEstimate estimate_orbit(const Study& study, double omega);

// Throws StudyError (exit status 2) naming the estimate when it exceeds the limits on `threads` cores.
void refuse_unbounded(const WorkEstimate& estimate, const Study& study, int threads);

}  // namespace whirl
