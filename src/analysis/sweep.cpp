#include "analysis/sweep.hpp"

#include <chrono>
#include <limits>
#include <mutex>

#include "analysis/parallel.hpp"
#include "analysis/speed_continuation.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

const char* to_string(Direction d) { return d == Direction::up ? "up" : "down"; }

std::optional<PeriodicAnchor> anchor_of(const SpeedResult& speed) {
  const Classification& c = speed.classification;
  if (c.response.kind != ResponseKind::periodic || !c.orbit.stable()) return std::nullopt;
  return PeriodicAnchor{speed.Omega, speed.final_state, c.response.period};
}

namespace {

// A speed as far as its successor depends on it. When the class still awaits the Lyapunov exponent
// (no stable periodic orbit), finish_speed() computes it from the recorded run's last section point.
struct SpeedDraft {
  SpeedResult result;
  bool needs_lyapunov = false;
  double lyapunov_tau = 0.0;
  State lyapunov_start = State::Zero();
};

SpeedDraft simulate_speed(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                          const State& initial, const SweepSettings& settings, const IntegrationStats& spent) {
  SimulationSettings simulation = settings.simulation;
  simulation.initial_state = initial;
  simulation.solver = with_budget_left(settings.simulation.solver, spent);
  if (!settings.keep_series) simulation.samples_per_period = 0;
  OrbitRun run = run_orbit(rotor, gains, Omega, simulation);
  run.stats += spent;  // the speed's whole cost so far, which its classification's budget counts
  const RotorSystem system(rotor, gains, Omega);
  SpeedDraft draft;
  SpeedResult& result = draft.result;
  result.Omega = Omega;
  draft.needs_lyapunov =
      !classify_periodic(system, run, settings.simulation.solver, settings.classify, result.classification);
  if (draft.needs_lyapunov) {
    draft.lyapunov_tau = run.section_tau.back();
    draft.lyapunov_start = run.section.back();
  }
  result.max_radius = run.max_radius;
  result.contact_fraction = run.contact_fraction;
  result.transient_periods = run.transient_periods;
  result.settled = run.settled;
  result.end_tau = run.end_tau;
  result.stats = run.stats;  // including a continuation attempt that was not accepted
  result.stats += result.classification.stats;
  const bool resolved = result.classification.response.kind != ResponseKind::unresolved;
  if (run.outcome == Outcome::running && !run.section.empty() && resolved) {
    const PeriodicOrbit& orbit = result.classification.orbit;
    // A confirmed orbit is the attractor itself, the best start for the next speed.
    result.final_state = (!draft.needs_lyapunov && orbit.converged) ? orbit.points.front() : run.section.back();
  } else {
    result.final_state = settings.simulation.initial_state;  // restart after a strike or an unresolved speed
  }
  result.section = std::move(run.section);
  result.series_tau = std::move(run.series_tau);
  result.series = std::move(run.series);
  return draft;
}

SpeedDraft draft_speed(const RotorParams& rotor, const ControllerGains& gains, double Omega, const State& initial,
                       const SweepSettings& settings, const std::vector<PeriodicAnchor>& anchors) {
  IntegrationStats spent;
  if (settings.continue_periodic && !anchors.empty())
    if (auto continued = continue_periodic_speed(rotor, gains, Omega, initial, anchors, settings, spent))
      return SpeedDraft{std::move(*continued)};
  return simulate_speed(rotor, gains, Omega, initial, settings, spent);
}

void finish_speed(const RotorParams& rotor, const ControllerGains& gains, const SweepSettings& settings,
                  const SpeedDraft& draft, SpeedResult& result) {
  if (!draft.needs_lyapunov) return;
  const RotorSystem system(rotor, gains, result.Omega);
  result.stats += classify_by_lyapunov(system, draft.lyapunov_tau, draft.lyapunov_start,
                                       settings.simulation.solver, settings.classify, result.classification,
                                       result.stats);
}

// Walk a chain's speeds in its direction. Only the state handed to the next speed is serial; each speed's
// Lyapunov exponent goes to the queue, and writes only that speed's slot.
void run_chain(const RotorParams& rotor, const SweepSettings& settings, ChainResult& chain, WorkQueue& queue,
               const std::function<void()>& speed_done) {
  const auto started = std::chrono::steady_clock::now();
  const ChainSpec& spec = chain.spec;
  const int count = static_cast<int>(spec.omegas.size());
  const bool continuing = settings.start == ChainStart::continuation;
  State state = settings.simulation.initial_state;
  std::vector<PeriodicAnchor> anchors;
  for (int step = 0; step < count; ++step) {
    const int index = spec.direction == Direction::up ? step : count - 1 - step;
    const State start = continuing ? state : settings.simulation.initial_state;
    SpeedDraft draft = draft_speed(rotor, spec.gains, spec.omegas[index], start, settings,
                                   continuing ? anchors : std::vector<PeriodicAnchor>{});
    state = draft.result.final_state;
    if (const auto anchor = anchor_of(draft.result)) {
      anchors.push_back(*anchor);
      if (anchors.size() > 2) anchors.erase(anchors.begin());
    } else {
      anchors.clear();
    }
    SpeedResult& slot = chain.speeds[index];
    slot = std::move(draft.result);
    if (!draft.needs_lyapunov) {
      if (speed_done) speed_done();
      continue;
    }
    draft.result = SpeedResult{};
    queue.submit([&rotor, &settings, &chain, &slot, &speed_done, draft = std::move(draft)]() {
      finish_speed(rotor, chain.spec.gains, settings, draft, slot);
      if (speed_done) speed_done();
    });
  }
  chain.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

}  // namespace

SpeedResult analyse_speed(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                          const State& initial, const SweepSettings& settings,
                          const std::vector<PeriodicAnchor>& anchors) {
  SpeedDraft draft = draft_speed(rotor, gains, Omega, initial, settings, anchors);
  SpeedResult result = std::move(draft.result);
  finish_speed(rotor, gains, settings, draft, result);
  return result;
}

std::vector<ChainResult> run_sweeps(const RotorParams& rotor, const std::vector<ChainSpec>& chains,
                                    const SweepSettings& settings, int threads, const SweepProgress& progress) {
  std::vector<ChainResult> results(chains.size());
  int total = 0;
  for (const ChainSpec& c : chains) total += static_cast<int>(c.omegas.size());
  std::mutex progress_mutex;
  int done = 0;
  const std::function<void()> speed_done = [&]() {
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, total);
  };
  // Whole chains are the first tasks; each queues its speeds' Lyapunov exponents behind it.
  WorkQueue queue;
  for (std::size_t i = 0; i < chains.size(); ++i) {
    results[i].spec = chains[i];
    results[i].speeds.resize(chains[i].omegas.size());
    queue.submit([&, i]() { run_chain(rotor, settings, results[i], queue, speed_done); });
  }
  queue.run(threads);
  return results;
}

}  // namespace whirl
