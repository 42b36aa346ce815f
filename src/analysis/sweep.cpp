#include "analysis/sweep.hpp"

#include <chrono>
#include <limits>
#include <mutex>

#include "analysis/parallel.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

const char* to_string(Direction d) { return d == Direction::up ? "up" : "down"; }

SpeedResult analyse_speed(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                          const State& initial, const SweepSettings& settings) {
  SimulationSettings simulation = settings.simulation;
  simulation.initial_state = initial;
  if (!settings.keep_series) simulation.samples_per_period = 0;
  OrbitRun run = run_orbit(rotor, gains, Omega, simulation);
  const RotorSystem system(rotor, gains, Omega);
  SpeedResult result;
  result.Omega = Omega;
  result.classification = classify(system, run, simulation.solver, settings.classify);
  result.max_radius = run.max_radius;
  result.contact_fraction = run.contact_fraction;
  result.transient_periods = run.transient_periods;
  result.settled = run.settled;
  result.end_tau = run.end_tau;
  result.stats = run.stats;
  result.stats += result.classification.stats;
  if (run.outcome == Outcome::running && !run.section.empty()) {
    const PeriodicOrbit& orbit = result.classification.orbit;
    // A confirmed orbit is the attractor itself, the best start for the next speed.
    result.final_state = (result.classification.response.kind == ResponseKind::periodic && orbit.converged)
                             ? orbit.points.front()
                             : run.section.back();
  } else {
    result.final_state = settings.simulation.initial_state;  // restart after a strike (docs/model.md)
  }
  result.section = std::move(run.section);
  result.series_tau = std::move(run.series_tau);
  result.series = std::move(run.series);
  return result;
}

namespace {

ChainResult run_chain(const RotorParams& rotor, const ChainSpec& spec, const SweepSettings& settings,
                      const std::function<void()>& speed_done) {
  const auto started = std::chrono::steady_clock::now();
  ChainResult chain;
  chain.spec = spec;
  const int count = static_cast<int>(spec.omegas.size());
  chain.speeds.resize(count);
  State state = settings.simulation.initial_state;
  for (int step = 0; step < count; ++step) {
    const int index = spec.direction == Direction::up ? step : count - 1 - step;
    const State start = settings.start == ChainStart::continuation ? state : settings.simulation.initial_state;
    chain.speeds[index] = analyse_speed(rotor, spec.gains, spec.omegas[index], start, settings);
    state = chain.speeds[index].final_state;
    if (speed_done) speed_done();
  }
  chain.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return chain;
}

}  // namespace

std::vector<ChainResult> run_sweeps(const RotorParams& rotor, const std::vector<ChainSpec>& chains,
                                    const SweepSettings& settings, int threads, const SweepProgress& progress) {
  std::vector<ChainResult> results(chains.size());
  int total = 0;
  for (const ChainSpec& c : chains) total += static_cast<int>(c.omegas.size());
  std::mutex progress_mutex;
  int done = 0;
  auto speed_done = [&]() {
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, total);
  };
  // Whole chains are the tasks; each result lands in its own slot, whichever worker ran it.
  parallel_for(static_cast<int>(chains.size()), threads,
               [&](int i) { results[i] = run_chain(rotor, chains[i], settings, speed_done); });
  return results;
}

}  // namespace whirl
