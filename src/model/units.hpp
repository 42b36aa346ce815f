// The machine behind the nondimensional model (docs/model.md, "State and units"): the nominal air gap g0, the
// mass m carried by the bearing plane, the bias current i_b and the reference frequency ω_n, with
// ω_n² = 4 Km i_b² / (m g0³). Plain data: a study's [units] table builds one; every conversion is one
// multiplication by a scale (to the machine's units) or one division by it (back), nothing else.
#pragma once

#include <cmath>
#include <numbers>

namespace whirl {

struct PhysicalUnits {
  double g0 = 0.0;       // nominal magnet air gap [m]
  double m = 0.0;        // mass carried by the bearing plane [kg]
  double i_b = 0.0;      // bias current [A]
  double omega_n = 0.0;  // reference frequency [rad/s]

  // ω_n from the actuator constant Km [N m²/A²] (a magnet pulls with Km (current / gap)²).
  static double omega_n_from_Km(double Km, double m, double g0, double i_b) {
    return std::sqrt(4.0 * Km * i_b * i_b / (m * g0 * g0 * g0));
  }
  // Km from ω_n, the inverse of omega_n_from_Km.
  double Km() const { return m * omega_n * omega_n * g0 * g0 * g0 / (4.0 * i_b * i_b); }

  // Scales: a nondimensional value times its scale is the physical value.
  double length_scale() const { return g0; }                                      // x/g0 → m
  double time_scale() const { return 1.0 / omega_n; }                             // τ → s
  double force_scale() const { return m * omega_n * omega_n * g0; }               // F/(m ω_n² g0) → N
  double current_scale() const { return i_b; }                                    // i/i_b → A
  double stiffness_scale() const { return m * omega_n * omega_n; }                // k/(m ω_n²) → N/m
  double power_scale() const { return force_scale() * g0 * omega_n; }             // force × velocity (g0 ω_n) → W
  double rpm_scale() const { return omega_n * 60.0 / (2.0 * std::numbers::pi); }  // Ω → rpm
  double hz_scale() const { return omega_n / (2.0 * std::numbers::pi); }          // Ω (or a frequency in ω_n) → Hz
  double micrometre_scale() const { return g0 * 1e6; }                            // x/g0 → µm

  double rpm(double Omega) const { return Omega * rpm_scale(); }
  double hz(double Omega) const { return Omega * hz_scale(); }
  double micrometres(double x) const { return x * micrometre_scale(); }
  double seconds(double tau) const { return tau * time_scale(); }
  double newtons(double F) const { return F * force_scale(); }
  double amperes(double i) const { return i * current_scale(); }
  double watts(double P) const { return P * power_scale(); }

  // A speed ramp's rate: dΩ/dτ → rpm/s (dω/dt = R ω_n² rad/s², × 60/2π) and back.
  double rpm_per_second(double rate) const { return rate * omega_n * rpm_scale(); }
  double rate_from_rpm_per_second(double rpm_s) const { return rpm_s / (omega_n * rpm_scale()); }

  double Omega_from_rpm(double rpm_value) const { return rpm_value / rpm_scale(); }
  double x_from_micrometres(double um) const { return um / micrometre_scale(); }
  double tau_from_seconds(double s) const { return s / time_scale(); }
  double F_from_newtons(double N) const { return N / force_scale(); }
  double i_from_amperes(double A) const { return A / current_scale(); }
};

}  // namespace whirl
