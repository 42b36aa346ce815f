// The rotor at a speed that changes in time (docs/model.md, "Run-up, coast-down and drop"): Ω(τ) = Ω0 + R·(τ − τ0)
// from a start τ0, with the forcing at the instantaneous phase φ(τ) = φ0 + Ω0 (τ − τ0) + R (τ − τ0)²/2. The
// imbalance carries the tangential term of the angular acceleration,
//     x: U (Ω² cos φ + R sin φ),   y: U (Ω² sin φ − R cos φ),
// and the TVS gain is P1 + P2 cos φ. A drop (MagnetSupply) cuts the control current, or the bias too.
//
// A separate system from RotorSystem, sharing its force code (forces.hpp) and guard layout, so that the
// constant-speed hot path keeps its own, simpler phase: here a step's stage phases are rotated from its start
// by the quadratic offset Ω(τ0) δ + R δ²/2, with the same short series (forcing.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "model/forces.hpp"
#include "model/forcing.hpp"
#include "model/mode_bits.hpp"
#include "model/params.hpp"
#include "model/rotor_system.hpp"
#include "model/state.hpp"

namespace whirl {

// What the magnets are fed: the controller's currents (normal), the bias alone (the control current cut to
// zero, every coil at its bias), or nothing (bias off too: no magnet force).
enum class MagnetSupply { normal, bias_only, off };

// Ω(τ) = Omega0 + rate·(τ − tau0), φ(τ) = phase0 + Omega0·(τ − tau0) + rate·(τ − tau0)²/2.
struct SpeedRamp {
  double tau0 = 0.0;
  double phase0 = 0.0;
  double Omega0 = 0.0;
  double rate = 0.0;  // dΩ/dτ

  double Omega_at(double tau) const { return Omega0 + rate * (tau - tau0); }
  double phase_at(double tau) const {
    const double d = tau - tau0;
    return phase0 + d * (Omega0 + 0.5 * rate * d);
  }
  // The first τ ≥ tau0 at which the phase has advanced by `advance` ≥ 0 from phase0 (Ω > 0 throughout), in
  // the form that stays accurate as the rate goes to zero: δ = 2a / (Ω0 + √(Ω0² + 2 R a)).
  double tau_at_advance(double advance) const {
    const double disc = std::max(0.0, Omega0 * Omega0 + 2.0 * rate * advance);
    return tau0 + 2.0 * advance / (Omega0 + std::sqrt(disc));
  }
};

// A point in time with what the right-hand side needs there: cos φ, sin φ and Ω.
struct RampTime {
  double tau;
  double cos;
  double sin;
  double Omega;
};

inline double tau_of(const RampTime& t) { return t.tau; }

class RampSystem {
 public:
  static constexpr int dim = 4;
  using Vector = State;
  using Mode = RotorSystem::Mode;
  static constexpr int guard_count = RotorSystem::guard_count;
  using Guards = RotorSystem::Guards;

  RampSystem(const RotorParams& rotor, const ControllerGains& gains, const SpeedRamp& ramp,
             MagnetSupply supply = MagnetSupply::normal)
      : rotor_(rotor), gains_(gains), ramp_(ramp), supply_(supply) {}

  const RotorParams& rotor() const { return rotor_; }
  const ControllerGains& gains() const { return gains_; }
  const SpeedRamp& ramp() const { return ramp_; }
  MagnetSupply supply() const { return supply_; }

  RampTime time_at(double tau) const {
    const double angle = ramp_.phase_at(tau);
    return {tau, std::cos(angle), std::sin(angle), ramp_.Omega_at(tau)};
  }
  // The stages rotated from the step's start by Ω(t0) δ + R δ²/2, δ = c_i h (the library per stage when a
  // step turns the phase by more than a quarter turn).
  template <std::size_t N>
  std::array<RampTime, N> stage_times(const RampTime& start, double h, const std::array<double, N>& nodes) const {
    std::array<RampTime, N> times;
    std::array<double, N> x, sin_x, cos_x;
    double largest = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double d = nodes[i] * h;
      x[i] = d * (start.Omega + 0.5 * ramp_.rate * d);
      largest = std::max(largest, std::abs(x[i]));
    }
    if (!(largest <= max_rotated_angle)) {
      for (std::size_t i = 0; i < N; ++i) times[i] = time_at(start.tau + nodes[i] * h);
      return times;
    }
    small_angle_sincos(x, series_terms(largest), sin_x, cos_x);
    for (std::size_t i = 0; i < N; ++i) {
      const double d = nodes[i] * h;
      times[i] = {start.tau + d, start.cos * cos_x[i] - start.sin * sin_x[i],
                  start.sin * cos_x[i] + start.cos * sin_x[i], start.Omega + ramp_.rate * d};
    }
    return times;
  }

  [[gnu::always_inline]] Vector derivative(const RampTime& t, const Vector& s, Mode mode) const {
    const ForceMode fm = force_mode(mode);
    Vec2 magnet = Vec2::Zero();
    if (supply_ != MagnetSupply::off) {
      const ControlCurrents currents = supply_ == MagnetSupply::normal
                                           ? control_currents(gains_, proportional_gain_at(gains_, t.cos), s)
                                           : ControlCurrents{0.0, 0.0, 0.0};
      magnet = magnet_force(rotor_, currents, s, fm);
    }
    const Vec2 contact = contact_force(rotor_, s, fm.contact());
    const double centripetal = rotor_.U * t.Omega * t.Omega, tangential = rotor_.U * ramp_.rate;
    Vector ds;
    ds[0] = s[2];
    ds[1] = s[3];
    ds[2] = magnet[0] + contact[0] + centripetal * t.cos + tangential * t.sin;
    ds[3] = magnet[1] + contact[1] + centripetal * t.sin - tangential * t.cos - rotor_.W;
    return ds;
  }
  Vector derivative(double tau, const Vector& s, Mode mode) const { return derivative(time_at(tau), s, mode); }

  // RotorSystem's guards; the coil guards only while the controller drives the coils (a cut supply holds every
  // coil at its bias or at zero, inside [0, i_max]: never clipped).
  void guards(double tau, const Vector& s, Guards& g) const {
    g[RotorSystem::contact_guard] = penetration(rotor_, s);
    if (rotor_.saturation.enabled && supply_ == MagnetSupply::normal) {
      const double Kp = proportional_gain_at(gains_, std::cos(ramp_.phase_at(tau)));
      const auto coils = coil_currents(control_currents(gains_, Kp, s));
      for (int k = 0; k < 4; ++k) {
        g[RotorSystem::coil_low_guard(k)] = coils[k];
        g[RotorSystem::coil_high_guard(k)] = rotor_.saturation.i_max - coils[k];
      }
    } else {
      for (int k = 0; k < 4; ++k) g[RotorSystem::coil_low_guard(k)] = g[RotorSystem::coil_high_guard(k)] = 1.0;
    }
    g[RotorSystem::pole_guard(0)] = pole_face_limit - s[0];
    g[RotorSystem::pole_guard(1)] = pole_face_limit + s[0];
    g[RotorSystem::pole_guard(2)] = pole_face_limit - s[1];
    g[RotorSystem::pole_guard(3)] = pole_face_limit + s[1];
  }
  Mode mode_at(double tau, const Vector& s) const {
    Guards g;
    guards(tau, s, g);
    return mode_of_guards<Mode>(g);
  }
  static bool is_terminal(int guard) { return RotorSystem::is_terminal(guard); }
  static bool may_graze(const Guards& g0, const Guards& g1, const Vector& y0, const Vector& y1, double h) {
    return RotorSystem::may_graze(g0, g1, y0, y1, h);
  }
  static bool in_contact(Mode mode) { return RotorSystem::in_contact(mode); }

  [[gnu::always_inline]] ForceMode force_mode(Mode mode) const {
    ForceMode m;
    m.set_contact(in_contact(mode));
    if (!rotor_.saturation.enabled || supply_ != MagnetSupply::normal) return m;
    for (int k = 0; k < 4; ++k) {
      const bool above_low = positive_side(mode, RotorSystem::coil_low_guard(k));
      const bool below_high = positive_side(mode, RotorSystem::coil_high_guard(k));
      m.set_coil(k, !above_low ? CoilClip::low : (!below_high ? CoilClip::high : CoilClip::none));
    }
    return m;
  }

 private:
  RotorParams rotor_;
  ControllerGains gains_;
  SpeedRamp ramp_;
  MagnetSupply supply_;
};

}  // namespace whirl
