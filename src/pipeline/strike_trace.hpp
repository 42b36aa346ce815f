// The path to a strike: when a detail speed's rotor reaches the pole face there is no steady orbit, spectrum
// or Poincaré map, but the trajectory up to the strike is the answer to "what happens there" — rerun the
// same start with the time series on, up to the strike.
#pragma once

#include <optional>
#include <vector>

#include "integrate/stroboscope.hpp"
#include "model/params.hpp"

namespace whirl {

struct StrikeTrace {        // filled by pipeline/strike_trace.cpp
  std::vector<double> tau;  // samples from τ0 up to the last sample before the strike
  std::vector<State> states;
  double strike_tau = 0.0;  // where the run met the strike test (|x| or |y| ≥ 0.98) or diverged
  int periods_skipped = 0;  // forcing periods before τ0 that are not recorded (a late strike)
};

// Rerun `settings.initial_state` at Ω with `samples` samples per forcing period, recording at most the last
// `max_periods` periods before the strike. None when this run does not strike (it then disagrees with the
// run that did: a broken invariant the caller reports).
std::optional<StrikeTrace> trace_to_strike(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                           const SimulationSettings& settings, double strike_tau, int samples = 256,
                                           int max_periods = 40);

}  // namespace whirl
