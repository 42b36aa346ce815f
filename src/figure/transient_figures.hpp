// Figures of a run-up and of a drop (docs/numerics.md, "Run-up, coast-down and drop"), as plain data like
// every builder: the radius against Ω(τ) per rate over the steady largest radius, the run-up's spectrogram
// of x + i·y, the drop's orbit in the clearance coloured by time, and r(τ) with the contact force against τ.
#pragma once

#include <string>
#include <vector>

#include "figure/figure.hpp"

namespace whirl {

struct RampCurve {  // one rate: the largest radius in each forcing period against Ω at its start
  double rate = 0.0;
  std::vector<double> omega, radius;
  double strike_omega = 0.0;  // NaN: no strike
  bool coast_down = false;    // from > to: drawn dashed, "↓" in its label
};
struct SteadyRadius {     // a continuation chain's largest radius per speed (NaN where it struck)
  std::string direction;  // "up", "down"
  std::vector<double> omega, radius;
};
struct RunupRadiusInput {
  ControllerLook controller;
  double clearance = 0.5;
  double strike_level = 0.98;
  std::vector<RampCurve> ramps;
  std::vector<SteadyRadius> steady;
  std::string title;  // empty: default; "-": none
};
// One line per rate (the controller's colour, darker the slower), the steady largest radius in grey per
// direction, the clearance dashed, each strike marked.
Figure runup_radius_figure(const RunupRadiusInput& in, Preset preset = Preset::screen);

struct SpectrogramColumn {  // one short-time full spectrum of x + i·y (analysis/runup.hpp ramp_spectrogram)
  double omega_from = 0.0, omega_to = 0.0;  // the speeds its window spans
  double omega_mid = 0.0;                   // the speed it is read at (columns in the ramp's order)
  double bin_width = 0.0;
  std::vector<double> frequency, power_db;  // signed frequency: < 0 backward whirl
};
struct ShortTimeSpectrum;  // analysis/runup.hpp
// The columns of a ramp's short-time spectra (analysis/runup.hpp ramp_spectrogram), as the figure takes them.
std::vector<SpectrogramColumn> spectrogram_columns(const std::vector<ShortTimeSpectrum>& spectra);

struct SpectrogramInput {
  ControllerLook controller;
  double rate = 0.0;
  std::vector<SpectrogramColumn> columns;
  std::vector<int> orders{-1, 1, 2};  // nΩ lines drawn
  double max_frequency = 0.0;         // |ω| shown (0: 3 × the largest Ω)
  double range_db = 60.0;             // colours span this far below the strongest cell
  int levels = 6;                     // in this many levels, each a legend entry (dB re g₀²)
  std::string title;
};
// Short-time full spectra of x + i·y against Ω, a colour per cell: forward whirl above zero, backward below.
Figure runup_spectrogram_figure(const SpectrogramInput& in, Preset preset = Preset::screen);

struct DropInput {
  ControllerLook controller;
  double omega = 0.0;
  double clearance = 0.5;
  double pole_face = 1.0;
  double tau_drop = 0.0;
  std::vector<double> tau, x, y, contact_force;
  std::string settled;           // the settled state, for the title
  double whirl_frequency = 0.0;  // NaN: none
  std::string title;
};
// The orbit in the clearance circle, in segments coloured from early (dark) to late (light).
Figure drop_orbit_figure(const DropInput& in, Preset preset = Preset::screen);
// Two panels: r(τ) against the clearance, and the normal contact force against τ; the drop time marked.
Figure drop_time_figure(const DropInput& in, Preset preset = Preset::screen);

}  // namespace whirl
