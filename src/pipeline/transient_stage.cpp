#include "pipeline/transient_stage.hpp"

#include <algorithm>
#include <functional>
#include <mutex>

#include "analysis/parallel.hpp"
#include "study/run_settings.hpp"

namespace whirl {

std::size_t slowest_ramp(const RunupSpec& spec) {
  return static_cast<std::size_t>(std::min_element(spec.rates.begin(), spec.rates.end()) - spec.rates.begin());
}

RunupSettings runup_settings(const Study& study, const RunupSpec& spec, std::optional<std::size_t> ramp) {
  RunupSettings settings;
  settings.sweep = sweep_settings(study, study.simulation.section_points);
  settings.samples_per_period = spec.samples_per_period;
  settings.branch_speeds = 0;  // the report compares each ramp with its own sweep instead
  settings.keep_history = false;
  settings.spectrogram = ramp && *ramp == slowest_ramp(spec) && study.figures.wants(FigureKind::runup_spectrogram);
  return settings;
}

RotorParams drop_rotor(const Study& study, const DropSpec& spec) {
  RotorParams rotor = study.rotor;
  if (spec.W) rotor.W = *spec.W;
  return rotor;
}

DropSettings drop_settings(const Study& study, const DropSpec& spec) {
  DropSettings settings;
  settings.sweep = sweep_settings(study, study.simulation.section_points);
  settings.Omega = spec.omega;
  settings.tau_drop = spec.tau;
  settings.duration = spec.duration;
  settings.supply = spec.bias_on ? MagnetSupply::bias_only : MagnetSupply::off;
  settings.deceleration = spec.deceleration;
  settings.samples_per_period = spec.samples_per_period;
  settings.keep_history = true;
  return settings;
}

TransientRuns run_transient_stage(const Study& study, int threads, const ResultCache& cache,
                                  const std::function<void(int, int)>& progress) {
  TransientRuns out;
  struct Task {
    std::size_t table = 0, ramp = 0;
    std::string key;
  };
  std::vector<Task> missing;
  std::vector<bool> needs_settle(study.runups.size(), false);
  for (std::size_t t = 0; t < study.runups.size(); ++t) {
    const RunupSpec& spec = study.runups[t];
    const ControllerSpec& c = *study.find_controller(spec.controller);
    RunupRun run;
    run.spec = spec;
    run.ramps.resize(spec.rates.size());
    for (std::size_t k = 0; k < spec.rates.size(); ++k) {
      const RunupSettings settings = runup_settings(study, spec, k);
      const std::string key = ResultCache::key_of({{"purpose", "runup"},
                                                   {"inputs", inputs_json(study.rotor, c.gains, settings.sweep)},
                                                   {"runup", transient_key_json(settings)},
                                                   {"ramp", {spec.from, spec.to, spec.rates[k]}}});
      ++out.entries;
      if (auto hit = cache.load_as(key, ramp_from_cache)) {
        run.ramps[k] = std::move(*hit);
        ++out.cached;
        continue;
      }
      missing.push_back({t, k, key});
      needs_settle[t] = true;
    }
    out.runups.push_back(std::move(run));
  }
  std::optional<std::string> drop_key;
  DropSettings drop;
  RotorParams drop_rotor_params;
  const ControllerSpec* drop_controller = nullptr;
  if (study.drop) {
    drop = drop_settings(study, *study.drop);
    drop_rotor_params = drop_rotor(study, *study.drop);
    out.drop_W = drop_rotor_params.W;
    drop_controller = study.find_controller(study.drop->controller);
    const std::string key =
        ResultCache::key_of({{"purpose", "drop"},
                             {"inputs", inputs_json(drop_rotor_params, drop_controller->gains, drop.sweep)},
                             {"drop", transient_key_json(drop)}});
    ++out.entries;
    if (auto hit = cache.load_as(key, drop_from_cache)) {
      out.drop = std::move(*hit);
      ++out.cached;
    } else {
      drop_key = key;
    }
  }
  // The settled attractor at each table's start (one per table that has a ramp to run), then the ramps and the
  // drop, each task writing only its own slot.
  std::vector<std::size_t> tables;
  for (std::size_t t = 0; t < needs_settle.size(); ++t)
    if (needs_settle[t]) tables.push_back(t);
  std::vector<SpeedResult> settled(study.runups.size());
  const int total = static_cast<int>(tables.size() + missing.size()) + (drop_key ? 1 : 0);
  int done = 0;
  std::mutex progress_mutex;
  auto step = [&]() {
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, total);
  };
  parallel_for(static_cast<int>(tables.size()), threads, [&](int i) {
    const RunupSpec& spec = study.runups[tables[i]];
    settled[tables[i]] = settle_at(study.rotor, study.find_controller(spec.controller)->gains, spec.from,
                                   runup_settings(study, spec).sweep);
    step();
  });
  parallel_for(static_cast<int>(missing.size()) + (drop_key ? 1 : 0), threads, [&](int i) {
    if (i == static_cast<int>(missing.size())) {
      out.drop = run_drop(drop_rotor_params, drop_controller->gains, drop);
      cache.store(*drop_key, drop_to_cache(*out.drop));
      step();
      return;
    }
    const Task& task = missing[i];
    const RunupSpec& spec = study.runups[task.table];
    const ControllerGains& gains = study.find_controller(spec.controller)->gains;
    const RunupSettings settings = runup_settings(study, spec, task.ramp);
    // As run_runup: one ramp from the settled attractor, or struck-at-start when that strikes.
    RampOutcome o =
        ramp_from_settled(study.rotor, gains, spec.from, spec.to, spec.rates[task.ramp], settled[task.table], settings);
    cache.store(task.key, ramp_to_cache(o));
    out.runups[task.table].ramps[task.ramp] = std::move(o);
    step();
  });
  return out;
}

}  // namespace whirl
