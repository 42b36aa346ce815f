// Bifurcation sweeps over the speed ratio Ω (docs/numerics.md, docs/architecture.md): a pure function from a list of
// continuation chains (controller × direction × speeds) to their results. A chain is sequential along Ω — each speed
// starts from the previous attractor — but only that attractor is: the confirmation of a continued orbit
// (basin check, its cycle) runs on the worker pool while the chain already shoots the next speed from it,
// and so do the Lyapunov exponents that classify the non-periodic speeds. Every task writes its own slot
// from its own inputs, and a speculative shot is kept only when the serial chain would have taken it, so
// the results do not depend on the thread count.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/classify.hpp"
#include "analysis/direction.hpp"
#include "integrate/stroboscope.hpp"
#include "model/params.hpp"

namespace whirl {

// Where each speed of a chain starts: from the previous speed's attractor (restarting from the initial
// state after a strike, docs/model.md), or from the initial state at every speed.
enum class ChainStart { continuation, initial_state };

struct ChainSpec {
  std::string controller;  // the study's controller name
  ControllerGains gains;
  Direction direction = Direction::up;
  std::vector<double> omegas;  // ascending; a down chain walks them from the top
};

struct SweepSettings {
  SimulationSettings simulation;  // initial state, transient cap, settle test, section points, solver
  ClassifySettings classify;
  ChainStart start = ChainStart::continuation;
  bool keep_series = false;  // keep each speed's time series (memory: only for small sweeps)
  // Continuation where the attractor is periodic (analysis/speed_continuation.hpp): accept the Newton-
  // corrected secant prediction without a transient when it is stable and the previous attractor lies in
  // its basin. Off: every speed is simulated (what the shortcut is tested against).
  bool continue_periodic = true;
  int continuation_pairs = 4;  // the basin check records n·(pairs + 1) periods from the previous state
};

// A confirmed stable period-n orbit of a chain: its section point at τ ≡ 0 (mod 2π/Ω), from which the next
// speed starts. A chain keeps the last two, when consecutive, for the secant prediction.
struct PeriodicAnchor {
  double Omega = 0.0;
  State point = State::Zero();
  int period = 1;
};

struct SpeedResult {  // filled by analysis/sweep.cpp, one per speed
  double Omega = 0.0;
  Classification classification;   // class, Newton orbit and multipliers, Lyapunov exponent, evidence
  std::vector<State> section;      // recorded section points (empty when the rotor struck the stator)
  std::vector<double> series_tau;  // time series, if SweepSettings::keep_series
  std::vector<State> series;
  double max_radius = 0.0;
  double contact_fraction = 0.0;
  int transient_periods = 0;
  bool settled = false;
  double end_tau = 0.0;               // τ of a strike or divergence (NaN otherwise)
  State final_state = State::Zero();  // where the next speed of a continuation starts
  IntegrationStats stats;             // integration + classification cost
};

// One speed: run from `initial`, classify, and report. With anchors (the chain's last confirmed periodic
// speeds, `initial` being the newest one's point) the continued orbit is tried first.
SpeedResult analyse_speed(const RotorParams& rotor, const ControllerGains& gains, double Omega, const State& initial,
                          const SweepSettings& settings, const std::vector<PeriodicAnchor>& anchors = {});

// The anchor a speed hands on, if its response is a confirmed stable periodic orbit.
std::optional<PeriodicAnchor> anchor_of(const SpeedResult& speed);

struct ChainResult {  // filled by analysis/sweep.cpp
  ChainSpec spec;
  std::vector<SpeedResult> speeds;  // in ascending Ω whatever the direction
  double seconds = 0.0;             // wall time of this chain
};

// (speeds done, speeds total); called from worker threads, serialised by the sweep.
using SweepProgress = std::function<void(int done, int total)>;

std::vector<ChainResult> run_sweeps(const RotorParams& rotor, const std::vector<ChainSpec>& chains,
                                    const SweepSettings& settings, int threads, const SweepProgress& progress = {});

}  // namespace whirl
