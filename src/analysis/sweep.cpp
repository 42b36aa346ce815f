#include "analysis/sweep.hpp"

#include <limits>
#include <mutex>

#include "analysis/parallel.hpp"
#include "analysis/speed_continuation.hpp"
#include "base/stopwatch.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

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

// The simulation of a speed from `initial`; `spent`: what a refused continuation already took of its budget.
OrbitRun simulate_run(const RotorParams& rotor, const ControllerGains& gains, double Omega, const State& initial,
                      const SweepSettings& settings, const IntegrationStats& spent) {
  SimulationSettings simulation = settings.simulation;
  simulation.initial_state = initial;
  simulation.solver = with_budget_left(settings.simulation.solver, spent);
  if (!settings.keep_series) simulation.samples_per_period = 0;
  OrbitRun run = run_orbit(rotor, gains, Omega, simulation);
  run.stats += spent;  // the speed's whole cost so far, which its classification's budget counts
  return run;
}

// The simulated run classified, as far as the chain needs it (the Lyapunov exponent may still be due).
SpeedDraft classify_run(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                        const SweepSettings& settings, OrbitRun run) {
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
  return classify_run(rotor, gains, Omega, settings, simulate_run(rotor, gains, Omega, initial, settings, spent));
}

void finish_speed(const RotorParams& rotor, const ControllerGains& gains, const SweepSettings& settings,
                  const SpeedDraft& draft, SpeedResult& result) {
  if (!draft.needs_lyapunov) return;
  const RotorSystem system(rotor, gains, result.Omega);
  result.stats += classify_by_lyapunov(system, draft.lyapunov_tau, draft.lyapunov_start, settings.simulation.solver,
                                       settings.classify, result.classification, result.stats);
}

std::vector<PeriodicAnchor> with_anchor(std::vector<PeriodicAnchor> anchors, const PeriodicAnchor& newest) {
  anchors.push_back(newest);
  if (anchors.size() > 2) anchors.erase(anchors.begin());
  return anchors;
}

// A speed's work done before the previous speed was decided, on the assumption of how it would be: the
// continued shot from a continued orbit not yet confirmed, or the simulation from the last section point of
// a simulated run whose periodic trials are still going on.
struct Speculation {
  int step = -1;
  ContinuedShot shot;
};
struct SpeculativeRun {
  int step = -1;
  OrbitRun run;
};

// Walk a chain's speeds in its direction. Only the state handed to the next speed is serial. A continued
// speed is confirmed (basin check, cycle) on the queue while the chain shoots the next speed from it; the
// shot is kept only if the confirmation accepts, so every speed gets exactly the inputs the serial chain
// would give it. Each non-periodic speed's Lyapunov exponent goes to the queue and writes only its slot.
void run_chain(const RotorParams& rotor, const SweepSettings& settings, ChainResult& chain, WorkQueue& queue,
               const std::function<void()>& speed_done) {
  const Stopwatch clock;
  const ChainSpec& spec = chain.spec;
  const int count = static_cast<int>(spec.omegas.size());
  const bool continuing = settings.start == ChainStart::continuation;
  auto omega_at = [&](int step) { return spec.omegas[spec.direction == Direction::up ? step : count - 1 - step]; };
  State state = settings.simulation.initial_state;
  std::vector<PeriodicAnchor> anchors;
  Speculation ahead;
  SpeculativeRun ahead_run;
  // A simulated speed. When its run did not settle (quasi-periodic or chaotic, most likely) the periodic
  // trials go to the queue while the chain simulates the next speed from the run's last section point —
  // its start if no trial finds a stable orbit, which the trials then confirm.
  auto simulate = [&](int step, double Omega, const State& start, const IntegrationStats& spent) {
    OrbitRun run = ahead_run.step == step ? std::move(ahead_run.run)
                                          : simulate_run(rotor, spec.gains, Omega, start, settings, spent);
    ahead_run = SpeculativeRun{};
    const bool speculate =
        continuing && step + 1 < count && run.outcome == Outcome::running && !run.settled && !run.section.empty();
    if (!speculate) return classify_run(rotor, spec.gains, Omega, settings, std::move(run));
    const State next_start = run.section.back();
    Pending<SpeedDraft> classified(queue, [&rotor, &settings, &spec, Omega, run = std::move(run)]() {
      return classify_run(rotor, spec.gains, Omega, settings, run);
    });
    OrbitRun next = simulate_run(rotor, spec.gains, omega_at(step + 1), next_start, settings, IntegrationStats{});
    SpeedDraft draft = classified.wait();
    // The serial chain would start the next speed from here, with no anchors, and nothing spent.
    if (!anchor_of(draft.result) && (draft.result.final_state.array() == next_start.array()).all())
      ahead_run = SpeculativeRun{step + 1, std::move(next)};
    return draft;
  };
  for (int step = 0; step < count; ++step) {
    const int index = spec.direction == Direction::up ? step : count - 1 - step;
    const double Omega = omega_at(step);
    const State start = continuing ? state : settings.simulation.initial_state;
    SpeedDraft draft;
    if (continuing && settings.continue_periodic && !anchors.empty()) {
      ContinuedShot shot = ahead.step == step ? std::move(ahead.shot)
                                              : shoot_continued_orbit(rotor, spec.gains, Omega, anchors, settings);
      ahead = Speculation{};
      const double previous_Omega = anchors.back().Omega;
      Pending<std::pair<std::optional<SpeedResult>, IntegrationStats>> confirmation(queue, [&, Omega]() {
        IntegrationStats spent = shot.spent;
        auto result = confirm_continued_orbit(rotor, spec.gains, Omega, start, previous_Omega, shot, settings, spent);
        return std::make_pair(std::move(result), spent);
      });
      if (shot.usable && step + 1 < count)
        ahead = Speculation{step + 1, shoot_continued_orbit(rotor, spec.gains, omega_at(step + 1),
                                                            with_anchor(anchors, anchor_of(Omega, shot)), settings)};
      auto [confirmed, spent] = confirmation.wait();
      if (confirmed) {
        draft.result = std::move(*confirmed);
      } else {
        ahead = Speculation{};
        draft = simulate(step, Omega, start, spent);
      }
    } else {
      draft = simulate(step, Omega, start, IntegrationStats{});
    }
    state = draft.result.final_state;
    if (const auto anchor = anchor_of(draft.result))
      anchors = with_anchor(std::move(anchors), *anchor);
    else
      anchors.clear();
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
  chain.seconds = clock.seconds();
}

}  // namespace

SpeedResult analyse_speed(const RotorParams& rotor, const ControllerGains& gains, double Omega, const State& initial,
                          const SweepSettings& settings, const std::vector<PeriodicAnchor>& anchors) {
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
