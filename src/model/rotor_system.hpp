// The rotor model as a hybrid system for the integrators: a smooth right-hand side per branch, and the
// guard functions whose zeros are the branch switches (contact onset/release, coil clip points) and the
// terminal event (rotor on the pole face). A branch is a bit mask: bit j set ⇔ guard j > 0 (mode_bits.hpp);
// it satisfies the integrators' HybridSystem contract (integrate/hybrid_system.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "model/forces.hpp"
#include "model/forcing.hpp"
#include "model/mode_bits.hpp"
#include "model/params.hpp"
#include "model/rhs.hpp"
#include "model/state.hpp"

namespace whirl {

// |x| or |y| at which the rotor is taken to have struck the stator (docs/model.md).
inline constexpr double pole_face_limit = 0.98;

class RotorSystem {
 public:
  static constexpr int dim = 4;
  using Vector = State;
  using Mode = std::uint32_t;

  // Guard layout: 0 contact (ε), 1–8 coil k low (a_k) and high (i_max − a_k), 9–12 pole faces.
  static constexpr int guard_count = 13;
  static constexpr int contact_guard = 0;
  static constexpr int coil_low_guard(int coil) { return 1 + 2 * coil; }   // a_k: the coil clips at 0
  static constexpr int coil_high_guard(int coil) { return 2 + 2 * coil; }  // i_max − a_k: it clips at i_max
  static constexpr int first_pole_guard = 9;                               // x = 0.98, −0.98, y = 0.98, −0.98
  static constexpr int pole_guard(int face) { return first_pole_guard + face; }
  using Guards = std::array<double, guard_count>;

  RotorSystem(const RotorParams& rotor, const ControllerGains& gains, double Omega)
      : rotor_(rotor), gains_(gains), Omega_(Omega) {}

  const RotorParams& rotor() const { return rotor_; }
  const ControllerGains& gains() const { return gains_; }
  double Omega() const { return Omega_; }

  // Forced inline (with force_mode): the compiler's size heuristics would otherwise keep this call, and the
  // small ForceMode it builds would go through memory, at every stage of every step.
  [[gnu::always_inline]] Vector derivative(double tau, const Vector& s, Mode mode) const {
    return whirl::derivative(rotor_, gains_, Omega_, tau, s, force_mode(mode));
  }
  Eigen::Matrix4d jacobian(double tau, const Vector& s, Mode mode) const {
    return whirl::jacobian(rotor_, gains_, Omega_, tau, s, force_mode(mode));
  }
  // A stepper's times are forcing phases: its stages rotated from the step's start, no sincos per stage.
  ForcingPhase time_at(double tau) const { return forcing_phase(Omega_, tau); }
  template <std::size_t N>
  std::array<ForcingPhase, N> stage_times(const ForcingPhase& start, double h,
                                          const std::array<double, N>& nodes) const {
    return stage_phases(Omega_, start, h, nodes);
  }
  [[gnu::always_inline]] Vector derivative(const ForcingPhase& phase, const Vector& s, Mode mode) const {
    return whirl::derivative(rotor_, gains_, Omega_, phase, s, force_mode(mode));
  }
  Eigen::Matrix4d jacobian(const ForcingPhase& phase, const Vector& s, Mode mode) const {
    return whirl::jacobian(rotor_, gains_, phase, s, force_mode(mode));
  }

  void guards(double tau, const Vector& s, Guards& g) const;
  Mode mode_at(double tau, const Vector& s) const;
  static bool is_terminal(int guard) { return guard >= first_pole_guard; }
  // A step that starts and ends out of contact (or in it) may still have crossed ε = 0 twice (a graze):
  // only if its radius turns inside it towards the surface — a maximum out of contact (r r' from ≥ 0 to
  // ≤ 0), a minimum in contact — and it ends within reach of the surface. Then the integrator samples
  // inside the step. A step is one smooth branch resolved to the tolerance: its radius turns at most once.
  static bool may_graze(const Guards& g0, const Guards& g1, const Vector& y0, const Vector& y1, double h) {
    const double rate0 = y0[0] * y0[2] + y0[1] * y0[3], rate1 = y1[0] * y1[2] + y1[1] * y1[3];
    const bool turns = g0[contact_guard] < 0.0 ? rate0 >= 0.0 && rate1 <= 0.0 : rate0 <= 0.0 && rate1 >= 0.0;
    if (!turns) return false;
    const double reach =
        std::abs(h) * (std::sqrt(y0[2] * y0[2] + y0[3] * y0[3]) + std::sqrt(y1[2] * y1[2] + y1[3] * y1[3]));
    return std::min(std::abs(g0[contact_guard]), std::abs(g1[contact_guard])) < reach;
  }
  static bool in_contact(Mode mode) { return positive_side(mode, contact_guard); }
  [[gnu::always_inline]] ForceMode force_mode(Mode mode) const;

 private:
  RotorParams rotor_;
  ControllerGains gains_;
  double Omega_;
};

// Inline: the integrator asks for the guards at every step end and for the force branch at every stage.
inline void RotorSystem::guards(double tau, const Vector& s, Guards& g) const {
  g[contact_guard] = penetration(rotor_, s);
  if (rotor_.saturation.enabled) {
    const auto coils = coil_currents(control_currents(gains_, Omega_, tau, s));
    for (int k = 0; k < 4; ++k) {
      g[coil_low_guard(k)] = coils[k];
      g[coil_high_guard(k)] = rotor_.saturation.i_max - coils[k];
    }
  } else {
    for (int k = 0; k < 4; ++k) g[coil_low_guard(k)] = g[coil_high_guard(k)] = 1.0;  // never crossed
  }
  g[pole_guard(0)] = pole_face_limit - s[0];
  g[pole_guard(1)] = pole_face_limit + s[0];
  g[pole_guard(2)] = pole_face_limit - s[1];
  g[pole_guard(3)] = pole_face_limit + s[1];
}

[[gnu::always_inline]] inline ForceMode RotorSystem::force_mode(Mode mode) const {
  ForceMode m;
  m.set_contact(in_contact(mode));
  if (!rotor_.saturation.enabled) return m;  // the coil guards are never crossed: no coil is clipped
  for (int k = 0; k < 4; ++k) {
    const bool above_low = positive_side(mode, coil_low_guard(k));
    const bool below_high = positive_side(mode, coil_high_guard(k));
    m.set_coil(k, !above_low ? CoilClip::low : (!below_high ? CoilClip::high : CoilClip::none));
  }
  return m;
}

}  // namespace whirl
