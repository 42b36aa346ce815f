// The stroboscopic Poincaré section of docs/numerics.md: integrate from the initial state, end the transient
// when the section points have settled (or at the cap), then record section points at τ_k = (2πk + φ)/Ω
// exactly, with the time series and contact statistics of the recorded periods.
#pragma once

#include <vector>

#include "integrate/solver.hpp"
#include "model/params.hpp"
#include "model/state.hpp"

namespace whirl {

struct SimulationSettings {
  State initial_state = State::Zero();  // at τ = 0 (docs/numerics.md)
  double section_phase = 0.0;           // φ: the section is at Ωτ ≡ φ (mod 2π)
  int transient_periods = 1000;         // cap on the transient, in forcing periods
  int min_transient_periods = 0;        // never end the transient before this many periods
  double settle_tol = 1e-9;             // the transient ends when section points repeat to this (∞-norm)
  int section_points = 256;             // recorded after the transient
  int samples_per_period = 64;          // time-series samples per forcing period (0: no time series)
  SolverSettings solver;
};

struct OrbitRun {  // filled by integrate/stroboscope.cpp
  double Omega = 0.0;
  std::vector<State> section;          // after the transient, one per forcing period, in time order
  std::vector<double> section_tau;     // their times τ_k
  int transient_periods = 0;           // periods integrated before recording began
  bool settled = false;                // the settle test ended the transient (false: the cap did)
  int settled_period = 0;              // the n with which the settle test passed (0 when capped)
  Outcome outcome = Outcome::running;  // struck-stator, diverged or unresolved (budget, underflow) end it early
  double end_tau = 0.0;                // τ where the run stopped early (NaN when running)
  std::vector<double> series_tau;      // time series over the recorded periods, samples_per_period each
  std::vector<State> series;
  double max_radius = 0.0;        // over the recorded periods; after a strike, over the whole run to it
  double contact_fraction = 0.0;  // fraction of recorded time with ε > 0
  IntegrationStats stats;
};

OrbitRun run_orbit(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                   const SimulationSettings& settings);

// The smallest n ≤ max_period with |P_{k−j} − P_{k−j−n}|∞ < tol for j = 0 … 2n−1 over the most recent
// points (newest last), or 0. Two full repetitions guard against a coincidental near-return.
int repeating_period(const std::vector<State>& recent, double tol, int max_period = 16);

// Section time τ_k = (2πk + φ)/Ω.
double section_time(double Omega, double phase, long k);

}  // namespace whirl
