// Before a run starts: how much integration and memory it needs, from the study alone, so that a run that
// cannot finish (or would exhaust memory) is refused as bad input with its estimate instead of running
// for days or meeting the OOM killer. The estimate is an upper bound in the worst case (every speed runs
// its full transient cap), in forcing periods weighted by how long a period is at each speed.
#pragma once

#include <string>
#include <vector>

#include "study/study.hpp"

namespace whirl {

struct WorkEstimate {
  double periods = 0.0;       // forcing periods integrated, worst case (transient caps reached)
  double work = 0.0;          // the same, each weighted by max(1, 1/Ω) (a slow speed's period is long)
  double bytes = 0.0;         // results held in memory (section points, time series)
  double core_seconds = 0.0;  // work × the measured cost of a period at the study's tolerance
};

// Cost of one forcing period near Ω = 1 at tolerance 1e-9 on one core (DOPRI5 with contact events: about
// 660 right-hand-side evaluations of ~72 ns, measured by tests/bench/sweep_bench), in seconds.
inline constexpr double seconds_per_period = 50e-6;
// Refused: a run whose worst case needs more than a day on the cores it has, or more than half the memory.
inline constexpr double max_wall_seconds = 24 * 3600.0;

// `whirl report`: sweeps (with onset bisection), detail speeds and the cascade.
WorkEstimate estimate_report(const Study& study);
// `whirl sweep` over `omegas` in `chains` directions (with onset bisection).
WorkEstimate estimate_sweep(const Study& study, const std::vector<double>& omegas, int chains);
// `whirl orbit` at one speed.
WorkEstimate estimate_orbit(const Study& study, double omega);

// Throws StudyError (exit status 2) naming the estimate when it exceeds the limits on `threads` cores.
void refuse_unbounded(const WorkEstimate& estimate, const Study& study, int threads);

}  // namespace whirl
