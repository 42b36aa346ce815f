// Figures of the machine's view (docs/interfaces.md, "Units, bearing loads and the AMB standards"): the
// ISO 14839-3 sensitivity of each controller's linearised loop with the zone limits, the bearing loads against
// the speed with the amplifier's limit, and a coil-current time history at one speed. Plain data, like every
// builder (builders.hpp); the report fills the inputs (src/output/machine_figures.cpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "figure/figure.hpp"

namespace whirl {

struct SensitivityCurve {
  ControllerLook controller;
  std::string label;  // legend text (the controller's label, or "TVS, harmonic at Ω = 0.7")
  LineStyle style = LineStyle::solid;
  std::vector<double> omega, gain;  // ω / ω_n and |S| (or the lifted gain)
};
struct SensitivityInput {
  std::vector<SensitivityCurve> curves;
  std::array<double, 3> zones{3, 4, 5};  // A/B, B/C, C/D limits on |S|
  double hz_per_omega = 0.0;             // > 0: the x label also says what ω/ω_n = 1 is in Hz
  std::string title;
};
// |S| against ω/ω_n on a log axis, with the three zone limits as tagged horizontal lines.
Figure sensitivity_figure(const SensitivityInput& in, Preset preset = Preset::screen);

struct LoadsCurve {
  ControllerLook controller;
  std::vector<double> sweep_omega, sweep_contact_force;  // along the sweep (NaN: struck)
  std::vector<double> sweep_coil_peak;                   // along the sweep, if computed (NaN: struck), else empty
  std::vector<double> detail_omega, detail_coil_peak, detail_contact_force;  // at the detail speeds
};
struct LoadsInput {
  std::vector<LoadsCurve> curves;
  double i_max = 3.0;        // the amplifier's limit, / i_b
  double current_scale = 0;  // > 0: A per unit current (labels)
  double force_scale = 0;    // > 0: N per unit force
  double rpm_per_omega = 0;  // > 0: rpm of Ω = 1
  std::string title;
};
// Two panels against Ω: the peak coil current demand along the sweep and at the detail speeds with the limit
// i_max drawn, and the peak contact force along the sweep (from its largest radius) and at the detail speeds.
Figure loads_figure(const LoadsInput& in, Preset preset = Preset::screen);

struct CurrentHistoryInput {
  ControllerLook controller;
  double omega = 0.0;
  std::vector<double> tau;                  // the last few forcing periods
  std::array<std::vector<double>, 4> coil;  // demanded coil currents x1, x2, y1, y2 (/ i_b)
  double i_max = 3.0;
  double current_scale = 0;    // > 0: A per unit (label)
  double seconds_per_tau = 0;  // > 0: the x label says what τ = 1 is
  std::string title;
};
// The four demanded coil currents against τ, with 0 and i_max drawn (what a unipolar amplifier can give).
Figure current_history_figure(const CurrentHistoryInput& in, Preset preset = Preset::screen);

}  // namespace whirl
