// The computing stage of a report: every sweep, onset, detail speed, cascade and stability check a study
// asks for, run in parallel where the pieces are independent, reusing cached results.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/mathieu.hpp"
#include "analysis/onset.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/stability.hpp"
#include "analysis/sweep.hpp"
#include "pipeline/census_result.hpp"
#include "pipeline/map_result.hpp"
#include "pipeline/strike_trace.hpp"
#include "pipeline/transient_stage.hpp"
#include "study/study.hpp"

namespace whirl {

struct DetailResult {                // filled by pipeline/runs.cpp: one controller at one detail speed
  SpeedResult speed;                 // from simulation.initial_state, with its time series
  std::optional<Spectrum> spectrum;  // of x, over detail.spectrum_periods periods (none if it struck)
  std::optional<Spectrum> full;      // of x + i·y
  std::vector<Peak> peaks, full_peaks;
  std::optional<StrikeTrace> strike;  // the path up to the strike, when the rotor struck the stator here
};

struct CascadeSpectrum {  // one spectrum of the cascade plot
  double Omega = 0.0;
  std::optional<Spectrum> spectrum;  // none when the rotor struck the stator at this speed
  std::optional<Spectrum> full;      // of x + i·y (the waterfall figure), none when struck
};

struct BasinSlice {  // filled by pipeline/census_stage.cpp: the census of a grid of starts in the (x, y) plane
  double Omega = 0.0;
  double velocity_x = 0.0, velocity_y = 0.0;  // every start's velocity
  std::vector<double> x, y;                   // grid centres, ascending
  std::vector<int> start;  // row-major (y outer): the census start of each cell, −1 outside the disc
  SpeedCensus census;
};

struct ControllerResults {  // filled by pipeline/runs.cpp, one per study controller
  ControllerSpec spec;
  std::vector<ChainResult> chains;         // one per sweep direction, in the study's order
  std::vector<Onset> onsets;               // one per chain
  std::vector<DetailResult> details;       // one per detail speed
  std::vector<CascadeSpectrum> cascade;    // ascending Ω
  MathieuSweep mathieu;                    // at every sweep speed (contact-free, linearised)
  std::optional<StabilityChart> chart;     // Ω × P2 tongues, TVS controllers only
  std::optional<StabilityPass> stability;  // period-1 branch continued past the onset, bifurcation types
  std::optional<CensusResult> census;      // the attractor census, when the study has [attractors]
  std::vector<BasinSlice> slices;          // per detail speed: at rest, then at (0, attractors.velocity_bound)
  const ChainResult* chain(Direction d) const;
  // The chain figures, claims and the stability pass use: the upward sweep (the paper's), else the first.
  const ChainResult* main_chain() const;
  const Onset* onset(Direction d) const;
};

struct StudyResults {                          // filled by pipeline/runs.cpp
  std::vector<ControllerResults> controllers;  // in the study's order
  std::vector<MapResult> maps;                 // the study's [[map]]s, in its order (pipeline/map_stage.cpp)
  TransientRuns transients;                    // the study's [[runup]]s and [drop] (pipeline/transient_stage.cpp)
  std::map<std::string, double> seconds;       // wall time per stage
  int threads = 1;
  int cache_hits = 0;
  // Per stage: how many of its results came from the cache, of how many ("sweeps": chains, "details",
  // "cascade": speeds); stages without cached results are absent.
  std::map<std::string, std::pair<int, int>> cached;
  int cache_discarded = 0;           // entries that failed their check and were recomputed
  std::string cache_discard_reason;  // the first such entry and why
};

struct RunOptions {
  int threads = 1;
  std::optional<std::filesystem::path> cache_directory;  // none: --no-cache
  // Called as work completes: (stage, done, total). May be called from worker threads, serialised.
  std::function<void(const std::string& stage, int done, int total)> progress;
};

StudyResults run_study(const Study& study, const RunOptions& options);

// "p = 1.255, d = 0.045" or "P1 = 1.8, P2 = 0.05, d = 0.045": a controller's gains for captions and tables.
std::string gains_text(const ControllerSpec& controller);

}  // namespace whirl
