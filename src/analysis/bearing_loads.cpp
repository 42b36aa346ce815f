#include "analysis/bearing_loads.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/forces.hpp"

namespace whirl {

BearingLoads bearing_loads(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                           const std::vector<double>& tau, const std::vector<State>& series) {
  BearingLoads out;
  const std::size_t n = std::min(tau.size(), series.size());
  out.samples = static_cast<int>(n);
  if (n == 0) return out;
  std::array<double, 2> axis_sq{};
  std::array<double, 4> coil_sq{};
  out.coil_max = -std::numeric_limits<double>::infinity();
  out.coil_min = std::numeric_limits<double>::infinity();
  int in_contact = 0;
  double power_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const State& s = series[k];
    const ControlCurrents c = control_currents(gains, Omega, tau[k], s);
    const std::array<double, 2> axis{c.i_x, c.i_y};
    for (int a = 0; a < 2; ++a) {
      out.axis_peak[a] = std::max(out.axis_peak[a], std::fabs(axis[a]));
      axis_sq[a] += axis[a] * axis[a];
    }
    const std::array<double, 4> coil = coil_currents(c);
    for (int j = 0; j < 4; ++j) {
      out.coil_peak[j] = std::max(out.coil_peak[j], coil[j]);
      coil_sq[j] += coil[j] * coil[j];
      out.coil_max = std::max(out.coil_max, coil[j]);
      out.coil_min = std::min(out.coil_min, coil[j]);
    }
    const Vec2 magnet = magnet_force(rotor, c, s, force_mode_at(rotor, c, s));
    out.magnet_force_peak = std::max(out.magnet_force_peak, magnet.norm());
    const double eps = penetration(rotor, s);
    if (eps > 0.0) {
      ++in_contact;
      out.contact_force_peak = std::max(out.contact_force_peak, contact_force(rotor, s).norm());
      out.penetration_peak = std::max(out.penetration_peak, eps);
      // Friction −Ft t̂ with Ft = μ Kc ε and t̂ = (−y, x)/r, against the velocity (x', y').
      const double r = radius(s);
      const double power = -rotor.mu * rotor.Kc * eps * (-s[1] * s[2] + s[0] * s[3]) / r;
      power_sum += power;
      out.friction_power_peak = std::max(out.friction_power_peak, std::fabs(power));
    }
  }
  const double count = static_cast<double>(n);
  for (int a = 0; a < 2; ++a) out.axis_rms[a] = std::sqrt(axis_sq[a] / count);
  for (int j = 0; j < 4; ++j) out.coil_rms[j] = std::sqrt(coil_sq[j] / count);
  out.headroom = rotor.saturation.i_max - out.coil_max;
  out.saturates = !(out.headroom > 0.0 && out.coil_min > 0.0);
  out.saturation_margin = std::max(0.0, std::min(out.headroom, out.coil_min));
  out.contact_fraction = in_contact / count;
  out.friction_power_mean = power_sum / count;
  return out;
}

BearingLoads orbit_loads(const RotorParams& rotor, const ControllerGains& gains, double Omega, const State& start,
                         int periods, const SimulationSettings& settings) {
  SimulationSettings s = settings;
  s.initial_state = start;
  s.section_phase = 0.0;
  s.transient_periods = 0;
  s.min_transient_periods = 0;
  s.section_points = std::max(1, periods);
  if (s.samples_per_period < 8) s.samples_per_period = 64;
  const OrbitRun run = run_orbit(rotor, gains, Omega, s);
  return bearing_loads(rotor, gains, Omega, run.series_tau, run.series);
}

double penetration_from_radius(const RotorParams& rotor, double max_radius) {
  return std::max(0.0, max_radius - rotor.clearance);
}

double contact_force_from_radius(const RotorParams& rotor, double max_radius) {
  return rotor.Kc * penetration_from_radius(rotor, max_radius) * std::sqrt(1.0 + rotor.mu * rotor.mu);
}

}  // namespace whirl
