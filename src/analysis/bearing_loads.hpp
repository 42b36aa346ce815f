// What the bearing has to deliver along a recorded orbit (docs/model.md's forces, evaluated on the time series):
// coil current demand per axis and coil, the magnet force, the margin to the amplifier's limit i_max, the
// auxiliary-bearing contact force, the penetration beyond its clearance and the friction power. Nondimensional
// like the model (currents / i_b, forces / (m ω_n² g0), power / (m ω_n³ g0²)); PhysicalUnits converts.
// Peaks are over the recorded samples (samples_per_period per forcing period), so a peak between two samples is
// under-read by at most the change over one sample interval.
#pragma once

#include <array>
#include <vector>

#include "integrate/stroboscope.hpp"
#include "model/params.hpp"
#include "model/state.hpp"

namespace whirl {

struct BearingLoads {
  int samples = 0;
  // The control currents i_x, i_y (per axis): peak |i| and RMS.
  std::array<double, 2> axis_peak{}, axis_rms{};
  // The demanded coil currents 1 − i_x, 1 + i_x, 1 − i_y, 1 + i_y (order of model/forces.hpp's Coil), before any
  // clipping: peak and RMS, and the largest and smallest over all four coils.
  std::array<double, 4> coil_peak{}, coil_rms{};
  double coil_max = 0.0, coil_min = 0.0;
  // i_max − coil_max (negative: a coil demands more than the amplifier gives) and, on the low side, coil_min
  // (negative: a unipolar amplifier would have to reverse the current); both clip.
  double headroom = 0.0;
  // max(0, min(headroom, coil_min)): zero exactly when some sample's demand lies outside [0, i_max], i.e. when a
  // saturating amplifier clips (model.saturation); positive: the distance to the nearer limit.
  double saturation_margin = 0.0;
  bool saturates = false;  // some demand outside (0, i_max)
  // |(Fx, Fy)| of the magnets, with the study's saturation applied (what acts on the rotor): peak.
  double magnet_force_peak = 0.0;
  // Auxiliary bearing: |contact force| peak (normal and friction together), fraction of samples in contact,
  // peak penetration ε = r − c (0 when never in contact), and the power of friction on the rotor centre's motion
  // (−Ft t̂·v; negative: it takes energy from a forward whirl): mean over the samples and peak |·|.
  double contact_force_peak = 0.0;
  double contact_fraction = 0.0;
  double penetration_peak = 0.0;
  double friction_power_mean = 0.0;
  double friction_power_peak = 0.0;
};

// The loads along a time series (τ_k, s_k) of one controller at speed Ω (the gains give Kp(τ)). Samples are
// weighted equally: the series must be evenly spaced in τ, as a recorded run's is. Empty series: all zero.
BearingLoads bearing_loads(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                           const std::vector<double>& tau, const std::vector<State>& series);

// The loads over `periods` forcing periods from `start`, a section point at phase 0 (τ ≡ 0 mod 2π/Ω) of an
// attractor: one short run with no transient, `samples_per_period` samples a period, the settings' solver.
// Returns the loads (samples = 0 when the run struck before recording anything).
BearingLoads orbit_loads(const RotorParams& rotor, const ControllerGains& gains, double Omega, const State& start,
                         int periods, const SimulationSettings& settings);

// What a sweep speed's largest radius alone gives: the peak penetration max(0, r − c) and the peak contact force
// Kc ε √(1 + μ²) (the contact force grows with r alone).
double penetration_from_radius(const RotorParams& rotor, double max_radius);
double contact_force_from_radius(const RotorParams& rotor, double max_radius);

}  // namespace whirl
