// Run-up and coast-down (docs/numerics.md, "Run-up, coast-down and drop"): the rotor settled on its attractor
// at Ω_a, then driven through Ω(τ) = Ω_a ± R τ to Ω_b with the forcing at the instantaneous phase
// (model/ramp_system.hpp), events located as in every other run. One outcome per rate: did it get through,
// did it touch the auxiliary bearing or strike the stator and where, how far out it went, how long it was in
// contact and how hard, and whether it left the steady-state branch.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/sweep.hpp"
#include "analysis/transient_record.hpp"
#include "integrate/solver.hpp"
#include "model/params.hpp"

namespace whirl {

// Integrator steps a ramp is taken to need per forcing period: about twice the most measured (DOP853 at
// tolerance 1e-9, `whirl runup … --format json` stats: 11 contact-free, 28 with contact; docs/numerics.md).
// A ramp whose forcing periods times this exceed simulation.step_budget is refused before it starts.
inline constexpr double ramp_steps_per_period = 60.0;

// Forcing periods a ramp from `from` to `to` at |dΩ/dτ| = rate spans: (φ(τ_end) − φ(0)) / 2π with
// φ(τ_end) = |to² − from²| / (2 rate).
double ramp_periods(double from, double to, double rate);

struct RunupSettings {
  SweepSettings sweep;             // the settle at Ω_a (analyse_speed) and the solver of the ramp itself
  int samples_per_period = 16;     // history rows per forcing period (at the instantaneous phase)
  int branch_speeds = 0;           // steady-state speeds the ramp is compared with (0: no comparison)
  double branch_tolerance = 0.25;  // the ramp is off its branch where its radius differs by more than this fraction
  bool keep_history = true;
  bool spectrogram = false;  // fill RampOutcome::spectrogram (SpectrogramSettings' defaults) from the history
};

// The steady state at one speed of the ramp, against the ramp's largest radius in the forcing period in which it
// passes that speed (the n periods from it, for a period-n steady state).
struct RampBranchPoint {
  double Omega = 0.0;
  ResponseClass steady;
  double steady_radius = 0.0;
  double ramp_radius = 0.0;
  bool on_branch = true;
};

// Short-time full spectra of x + i·y over a ramp's history (samples_per_period rows a forcing period at
// equal phase steps): windows of whole forcing periods, each read at its middle speed as if sampled at that
// constant speed (the ramp changes Ω by 2πR/Ω per period: little across a window).
struct ShortTimeSpectrum {
  double omega_from = 0.0, omega_to = 0.0, omega_mid = 0.0;  // the speeds its window spans, and its middle
  int periods = 0;                                           // forcing periods in its window
  double bin_width = 0.0;                                    // Ω_mid / periods
  std::vector<double> frequency, power_db;                   // signed ω/ω_n (< 0 backward whirl), ascending
};
struct RampOutcome {
  double from = 0.0, to = 0.0, rate = 0.0;  // rate = |dΩ/dτ| > 0; from > to is a coast-down
  // passes (never touched the auxiliary bearing), contacts (touched it, got through), strikes-stator,
  // diverged, unresolved (step budget), or struck-at-start (the steady state at Ω_a strikes the stator)
  std::string verdict;
  Outcome outcome = Outcome::running;
  double duration = 0.0;  // τ of the whole ramp, |to − from| / rate
  double end_tau = 0.0;   // where it ended (duration, or the strike)
  double strike_tau = std::numeric_limits<double>::quiet_NaN(), strike_Omega = strike_tau;
  double first_contact_tau = strike_tau, first_contact_Omega = strike_tau;
  double max_radius = 0.0, max_radius_tau = strike_tau, max_radius_Omega = strike_tau;
  double contact_time = 0.0;
  int contacts = 0;
  double max_contact_force = 0.0, max_contact_force_Omega = strike_tau;
  ResponseClass start_class;  // the attractor at Ω_a
  double start_radius = 0.0;  // its largest radius
  std::vector<RampBranchPoint> branch;
  std::optional<double> left_branch_Omega;  // the first speed where the ramp is off the steady branch
  std::vector<double> envelope_Omega;       // Ω at the start of each forcing period
  std::vector<double> envelope_radius;      // the largest radius in that period
  std::vector<HistorySample> history;
  std::vector<ShortTimeSpectrum> spectrogram;  // RunupSettings::spectrogram: short-time spectra of x + i·y
  IntegrationStats stats;
  double seconds = 0.0;
};

// The settled attractor at Ω_a (analyse_speed from the study's initial state).
SpeedResult settle_at(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                      const SweepSettings& settings);

// One ramp from `start` (the state at τ = 0, forcing phase `phase0`) at |dΩ/dτ| = rate.
RampOutcome run_ramp(const RotorParams& rotor, const ControllerGains& gains, double from, double to, double rate,
                     const State& start, double phase0, const RunupSettings& settings);

// Fixed windows of `window_periods` periods, end to end.
std::vector<ShortTimeSpectrum> ramp_spectrogram(const RampOutcome& ramp, int samples_per_period, int window_periods);

// Windows sized per speed: N periods give a frequency resolution Ω/N while the speed changes by 2πRN/Ω across
// them; N = Ω/√(2πR) makes the two equal (the spectrogram's uncertainty balance), clamped to
// [min_periods, max_periods]. A window starts every max(1, N / hops_per_window) periods, so they overlap.
struct SpectrogramSettings {
  int min_periods = 4;
  int max_periods = 32;
  int hops_per_window = 4;
};
int spectrogram_window_periods(double Omega, double rate, const SpectrogramSettings& settings);
std::vector<ShortTimeSpectrum> ramp_spectrogram(const RampOutcome& ramp, int samples_per_period,
                                                const SpectrogramSettings& settings);

// One ramp from the attractor `settled` at `from` (settle_at); "struck-at-start", nothing ramped, when that
// strikes the stator, diverged or is unresolved.
RampOutcome ramp_from_settled(const RotorParams& rotor, const ControllerGains& gains, double from, double to,
                              double rate, const SpeedResult& settled, const RunupSettings& settings);

// Compare a ramp with a chain of steady states (`chain`, any direction): fills `branch` and `left_branch_Omega`
// at the chain's speeds the ramp reached, in the ramp's order; off the branch where the radii differ by more than
// `tolerance` of the steady one and by more than ramp_branch_floor, or where the steady state strikes the stator.
// The floor keeps a small orbit's start-up transient (the tangential forcing U dΩ/dτ switched on at τ = 0 rings
// the lightly damped rotor: 0.006 against a steady 0.003 at Ω = 0.1, paper rotor at 1e-3) off the verdict.
inline constexpr double ramp_branch_floor = 0.02;
void compare_ramp_with_branch(RampOutcome& ramp, const ChainResult& chain, double tolerance);

// Settle at `from` once, then one ramp per rate (and, with branch_speeds, one steady chain to compare with).
std::vector<RampOutcome> run_runup(const RotorParams& rotor, const ControllerGains& gains, double from, double to,
                                   const std::vector<double>& rates, const RunupSettings& settings);

}  // namespace whirl
