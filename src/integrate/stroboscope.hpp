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
  // The transient of an attractor that does not repeat ends when two consecutive windows of section points
  // agree in weighted mean and spread to this fraction of the spread (cloud_settled); 0: off.
  double settle_cloud_tol = 0.0;
  int section_points = 256;     // recorded after the transient
  int samples_per_period = 64;  // time-series samples per forcing period (0: no time series)
  SolverSettings solver;
};

struct OrbitRun {  // filled by integrate/stroboscope.cpp
  double Omega = 0.0;
  std::vector<State> section;          // after the transient, one per forcing period, in time order
  std::vector<double> section_tau;     // their times τ_k
  int transient_periods = 0;           // periods integrated before recording began
  bool settled = false;                // the settle test ended the transient (false: the cap did)
  int settled_period = 0;              // the n with which the settle test passed (0: the cloud test, or capped)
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

// The longest period the settle test looks for; its two repetitions need the newest 3·n section points.
constexpr int max_settle_period = 16;

// The smallest n ≤ max_period with |P_{k−j} − P_{k−j−n}|∞ < tol for j = 0 … 2n−1 over the most recent
// points (newest last), or 0. Two full repetitions guard against a coincidental near-return.
int repeating_period(const std::vector<State>& recent, double tol, int max_period = max_settle_period);

// The window of the cloud settle test, in periods, and for how many consecutive periods it must pass.
constexpr int cloud_window = 128;
constexpr int cloud_hold = 32;

// Weighted Birkhoff statistics of a window of section points: per state component the weighted mean and
// the weighted spread (root-mean-square deviation from that mean), with the smooth bump weight
// w(t) = exp(−1/(t(1 − t))), t = (j + 1)/(W + 1), which averages a quasi-periodic sequence far faster
// than the plain mean (no end effects) while a chaotic one keeps its 1/√W fluctuation.
struct CloudStatistics {
  State mean = State::Zero();
  State spread = State::Zero();
};
CloudStatistics cloud_statistics(const State* points, int count);

// The cloud settle test on the most recent points (newest last): the last 2·window of them split into two
// consecutive windows whose means and spreads agree to tol × (the newer window's spread, 2-norm over
// the components), ∞-norm. False with fewer than 2·window points.
bool cloud_settled(const std::vector<State>& recent, double tol, int window = cloud_window);

// Section time τ_k = (2πk + φ)/Ω.
double section_time(double Omega, double phase, long k);

}  // namespace whirl
