// The report's attractor census and basin slices ([attractors], docs/interfaces.md): every controller's census
// speeds and the basin slices at its detail speeds, each read from the result cache when it is there. What is
// missing is one list of tasks dealt over the MPI ranks under mpirun (rank 0 plans it, since the census starts
// include the sweeps' states that only rank 0 computes; the other ranks run run_census_worker), on threads
// inside each rank. The results are bitwise those of one process with one thread.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pipeline/cache.hpp"
#include "pipeline/runs.hpp"
#include "study/study.hpp"

namespace whirl {

// Rank 0 (or the only process), after the sweeps: fills each controller's census and slices. `progress` is
// (stage, done, total). Under mpirun every rank must reach it (rank 0) or run_census_worker (the others) once,
// when the study has [attractors].
void run_census_stage(const Study& study, int threads, const ResultCache& cache,
                      std::vector<ControllerResults>& results,
                      const std::function<void(const std::string&, int, int)>& progress = {});

// Ranks other than 0 under mpirun: compute the census tasks rank 0 deals out, and return. Nothing when the
// study has no [attractors].
void run_census_worker(const Study& study, int threads);

}  // namespace whirl
