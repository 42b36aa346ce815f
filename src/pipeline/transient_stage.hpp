// The report's run-ups and drop (docs/interfaces.md, "Run-up, coast-down and drop"): every [[runup]] table's ramps
// and the [drop], run as `whirl runup` and `whirl drop` run them, one cache entry per ramp and one for the drop.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/drop.hpp"
#include "analysis/runup.hpp"
#include "pipeline/cache.hpp"
#include "study/study.hpp"

namespace whirl {

struct RunupRun {  // one [[runup]] table
  RunupSpec spec;
  std::vector<RampOutcome> ramps;  // one per rate, in the table's order; no history rows (the envelope is kept)
};

struct TransientRuns {
  std::vector<RunupRun> runups;  // the study's [[runup]] tables, file order
  std::optional<DropOutcome> drop;
  double drop_W = 0.0;  // the gravity the drop ran under (drop.W, else model.W)
  int entries = 0, cached = 0;
};

// The settings a [[runup]] table's ramps and the [drop] run with (shared with the CLI's defaults). Ramp `ramp` of
// the table also keeps its short-time spectra when it is the table's slowest and the study draws the
// runup-spectrogram figure.
RunupSettings runup_settings(const Study& study, const RunupSpec& spec, std::optional<std::size_t> ramp = {});
// The table's slowest rate (the first of equal ones): the ramp whose spectrogram the report draws.
std::size_t slowest_ramp(const RunupSpec& spec);
DropSettings drop_settings(const Study& study, const DropSpec& spec);
// The rotor of the drop: the study's, under drop.W when the [drop] table sets it.
RotorParams drop_rotor(const Study& study, const DropSpec& spec);

// Every ramp and the drop on up to `threads` workers (the numbers do not depend on the count); `progress` is
// called after each (done, total).
TransientRuns run_transient_stage(const Study& study, int threads, const ResultCache& cache,
                                  const std::function<void(int, int)>& progress = {});

}  // namespace whirl
