#include "pipeline/runs.hpp"

#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>

#include "analysis/parallel.hpp"
#include "base/number_text.hpp"
#include "base/stopwatch.hpp"
#include "pipeline/cache.hpp"
#include "pipeline/census_stage.hpp"
#include "pipeline/map_stage.hpp"
#include "study/run_settings.hpp"

namespace whirl {

const ChainResult* ControllerResults::chain(Direction d) const {
  for (const ChainResult& c : chains)
    if (c.spec.direction == d) return &c;
  return nullptr;
}

const ChainResult* ControllerResults::main_chain() const {
  if (const ChainResult* up = chain(Direction::up)) return up;
  return chains.empty() ? nullptr : &chains.front();
}

std::string gains_text(const ControllerSpec& c) {
  std::string text;
  for (const StudyGain& g : study_gains(c.gains))
    text += (text.empty() ? "" : ", ") + std::string(g.name) + " = " + decimal_text(g.value);
  return text;
}

const Onset* ControllerResults::onset(Direction d) const {
  for (std::size_t i = 0; i < chains.size(); ++i)
    if (chains[i].spec.direction == d) return &onsets[i];
  return nullptr;
}

namespace {

// A speed with its time series, from the cache or computed (and then stored).
SpeedResult cached_speed(const ResultCache& cache, const Study& study, const ControllerSpec& c, double Omega,
                         const State& start, const SweepSettings& settings, const char* purpose) {
  const std::string key = ResultCache::key_of({{"purpose", purpose},
                                               {"inputs", inputs_json(study.rotor, c.gains, settings)},
                                               {"omega", Omega},
                                               {"start", {start[0], start[1], start[2], start[3]}}});
  if (auto hit = cache.load_as(key, speed_from_cache)) return std::move(*hit);
  SpeedResult speed = analyse_speed(study.rotor, c.gains, Omega, start, settings);
  cache.store(key, speed_to_cache(speed));
  return speed;
}

class Progress {
 public:
  Progress(const RunOptions& options, std::string stage, int total)
      : options_(options), stage_(std::move(stage)), total_(total) {}
  void step() {
    if (!options_.progress) return;
    std::lock_guard<std::mutex> lock(mutex_);
    options_.progress(stage_, ++done_, total_);
  }

 private:
  const RunOptions& options_;
  std::string stage_;
  int total_, done_ = 0;
  std::mutex mutex_;
};

void run_sweep_stage(const Study& study, const RunOptions& options, const ResultCache& cache,
                     std::vector<ControllerResults>& results, std::map<std::string, double>& seconds) {
  const SweepSettings settings = sweep_settings(study, study.sweep.section_points);
  const std::vector<double> omegas = study.sweep.omegas();
  struct Slot {
    std::size_t controller, chain;
    std::string key;
  };
  std::vector<ChainSpec> missing;
  std::vector<Slot> slots;
  for (std::size_t i = 0; i < results.size(); ++i) {
    ControllerResults& r = results[i];
    for (const ChainSpec& spec : chains_for(r.spec, study.sweep.directions, omegas)) {
      const std::string key = ResultCache::key_of({{"purpose", "chain"},
                                                   {"inputs", inputs_json(study.rotor, spec.gains, settings)},
                                                   {"direction", to_string(spec.direction)},
                                                   {"omegas", spec.omegas},
                                                   {"onset_tol", study.sweep.onset_tol}});
      r.chains.emplace_back();
      r.onsets.emplace_back();
      Onset onset;
      if (auto hit = cache.load_as(key, [&](const nlohmann::json& j) { return chain_from_cache(j, spec, onset); })) {
        r.chains.back() = std::move(*hit);
        r.onsets.back() = onset;
        continue;
      }
      missing.push_back(spec);
      slots.push_back({i, r.chains.size() - 1, key});
    }
  }
  Stopwatch stage;
  int total = 0;
  for (const ChainSpec& c : missing) total += static_cast<int>(c.omegas.size());
  Progress sweep_progress(options, "sweeps", total);
  const std::vector<ChainResult> computed =
      run_sweeps(study.rotor, missing, settings, options.threads, [&](int, int) { sweep_progress.step(); });
  seconds["sweeps"] = stage.lap();
  Progress onset_progress(options, "onsets", static_cast<int>(computed.size()));
  parallel_for(static_cast<int>(computed.size()), options.threads, [&](int k) {
    const Slot& slot = slots[k];
    ControllerResults& r = results[slot.controller];
    r.chains[slot.chain] = computed[k];
    r.onsets[slot.chain] = find_onset(study.rotor, computed[k], settings, study.sweep.onset_tol);
    cache.store(slot.key, chain_to_cache(computed[k], r.onsets[slot.chain]));
    onset_progress.step();
  });
  seconds["onsets"] = stage.seconds();
}

void run_detail_stage(const Study& study, const RunOptions& options, const ResultCache& cache,
                      std::vector<ControllerResults>& results) {
  SweepSettings settings = sweep_settings(study, detail_section_points(study));
  settings.keep_series = true;
  const int speeds = static_cast<int>(study.detail.speeds.size());
  for (ControllerResults& r : results) r.details.resize(speeds);
  Progress progress(options, "details", speeds * static_cast<int>(results.size()));
  parallel_for(speeds * static_cast<int>(results.size()), options.threads, [&](int task) {
    ControllerResults& r = results[task / speeds];
    const double Omega = study.detail.speeds[task % speeds];
    DetailResult& d = r.details[task % speeds];
    d.speed = cached_speed(cache, study, r.spec, Omega, study.simulation.initial_state, settings, "detail");
    std::vector<double> x, y;
    if (last_periods(d.speed, study.simulation.samples_per_period, study.detail.spectrum_periods, x, y)) {
      const int periods = static_cast<int>(x.size()) / study.simulation.samples_per_period;
      d.spectrum = power_spectrum(x, Omega, periods);
      d.full = full_spectrum(x, y, Omega, periods);
      const PeakOptions labels = peak_options(study, r.spec, d.speed.classification.response);
      d.peaks = find_peaks(*d.spectrum, labels);
      d.full_peaks = find_peaks(*d.full, labels);
    }
    if (d.speed.section.empty())
      d.strike = trace_to_strike(study.rotor, r.spec.gains, Omega, settings.simulation, d.speed.end_tau);
    progress.step();
  });
}

// Cascade spectra at evenly spread sweep speeds, each continued from the up sweep's attractor just below.
void run_cascade_stage(const Study& study, const RunOptions& options, const ResultCache& cache,
                       std::vector<ControllerResults>& results) {
  if (!study.figures.wants(FigureKind::cascade) && !study.figures.wants(FigureKind::waterfall)) return;
  SweepSettings settings = sweep_settings(study, cascade_periods);
  settings.keep_series = true;
  const std::vector<double> omegas = study.sweep.omegas();
  const int slices = std::min<int>(study.figures.cascade_speeds, static_cast<int>(omegas.size()));
  std::vector<int> grid;
  for (int k = 0; k < slices; ++k)
    grid.push_back(static_cast<int>(std::lround(k * (omegas.size() - 1.0) / std::max(1, slices - 1))));
  for (ControllerResults& r : results) r.cascade.resize(slices);
  Progress progress(options, "cascade", slices * static_cast<int>(results.size()));
  parallel_for(slices * static_cast<int>(results.size()), options.threads, [&](int task) {
    ControllerResults& r = results[task / slices];
    const int index = grid[task % slices];
    const ChainResult* chain = r.main_chain();
    const State start = (chain && index > 0) ? chain->speeds[index - 1].final_state : study.simulation.initial_state;
    const SpeedResult speed = cached_speed(cache, study, r.spec, omegas[index], start, settings, "cascade");
    CascadeSpectrum& slice = r.cascade[task % slices];
    slice.Omega = omegas[index];
    std::vector<double> x, y;
    if (last_periods(speed, study.simulation.samples_per_period, cascade_periods, x, y)) {
      const int periods = static_cast<int>(x.size()) / study.simulation.samples_per_period;
      slice.spectrum = power_spectrum(x, slice.Omega, periods);
      slice.full = full_spectrum(x, y, slice.Omega, periods);
    }
    progress.step();
  });
}

void run_mathieu_stage(const Study& study, const RunOptions& options, std::vector<ControllerResults>& results) {
  const std::vector<double> omegas = study.sweep.omegas();
  for (ControllerResults& r : results) {
    r.mathieu = mathieu_sweep(study.rotor, r.spec.gains, omegas);
    if (!time_varying(r.spec.gains.kind) || !study.figures.wants(FigureKind::mathieu)) continue;
    std::vector<double> chart_omega, chart_P2;
    const int nO = study.stability.mathieu_omega_count, nP = study.stability.mathieu_P2_count;
    for (int i = 0; i < nO; ++i)
      chart_omega.push_back(study.sweep.from + (study.sweep.to - study.sweep.from) * i / (nO - 1.0));
    for (int j = 0; j < nP; ++j) chart_P2.push_back(study.stability.mathieu_P2_max * j / (nP - 1.0));
    r.chart = stability_chart(study.rotor, r.spec.gains, chart_omega, chart_P2, options.threads);
  }
}

// Continue each controller's period-1 orbit past its onset and type the bifurcation (main chain: up).
void run_stability_stage(const Study& study, const RunOptions& options, std::vector<ControllerResults>& results) {
  if (!study.stability.floquet) return;
  const StabilitySettings settings = stability_settings(study);
  parallel_for(static_cast<int>(results.size()), options.threads, [&](int i) {
    ControllerResults& r = results[i];
    if (const ChainResult* chain = r.main_chain())
      r.stability = stability_pass(study.rotor, r.spec.gains, *chain, settings);
  });
}

}  // namespace

StudyResults run_study(const Study& study, const RunOptions& options) {
  StudyResults results;
  results.threads = options.threads;
  const ResultCache cache(options.cache_directory);
  for (const ControllerSpec& c : study.controllers) {
    results.controllers.emplace_back();
    results.controllers.back().spec = c;
  }
  int hits = 0;
  // Maps first: under mpirun the other ranks wait for their share of the chains, not for the whole report.
  if (!study.maps.empty()) {
    const Stopwatch maps_watch;
    MapStageCount count;
    results.maps = run_map_stage(study, study_maps(study), options.threads, cache, count, [&](int done, int total) {
      if (options.progress) options.progress("maps", done, total);
    });
    results.seconds["maps"] = maps_watch.seconds();
    results.cached["maps"] = {count.cached, count.total};
    hits = cache.hits();
  }
  run_sweep_stage(study, options, cache, results.controllers, results.seconds);
  int chains = 0;
  for (const ControllerResults& r : results.controllers) chains += static_cast<int>(r.chains.size());
  results.cached["sweeps"] = {cache.hits() - hits, chains};
  hits = cache.hits();
  Stopwatch stage;
  run_detail_stage(study, options, cache, results.controllers);
  results.seconds["details"] = stage.lap();
  results.cached["details"] = {cache.hits() - hits,
                               static_cast<int>(study.detail.speeds.size() * results.controllers.size())};
  hits = cache.hits();
  run_cascade_stage(study, options, cache, results.controllers);
  results.seconds["cascade"] = stage.lap();
  int slices = 0;
  for (const ControllerResults& r : results.controllers) slices += static_cast<int>(r.cascade.size());
  if (slices > 0) results.cached["cascade"] = {cache.hits() - hits, slices};
  if (study.attractors.enabled) {
    hits = cache.hits();
    run_census_stage(study, options.threads, cache, results.controllers, options.progress);
    int entries = static_cast<int>(study.attractors.speeds.size() * results.controllers.size());
    for (const ControllerResults& r : results.controllers) entries += static_cast<int>(r.slices.size());
    results.seconds["census"] = stage.lap();
    results.cached["census"] = {cache.hits() - hits, entries};
  }
  run_mathieu_stage(study, options, results.controllers);
  results.seconds["mathieu"] = stage.lap();
  run_stability_stage(study, options, results.controllers);
  results.seconds["stability"] = stage.lap();
  if (!study.runups.empty() || study.drop) {
    results.transients = run_transient_stage(study, options.threads, cache, [&](int done, int total) {
      if (options.progress) options.progress("transients", done, total);
    });
    results.seconds["transients"] = stage.lap();
    results.cached["transients"] = {results.transients.cached, results.transients.entries};
  }
  results.cache_hits = cache.hits();
  results.cache_discarded = cache.discarded();
  results.cache_discard_reason = cache.first_discard_reason();
  return results;
}

}  // namespace whirl
