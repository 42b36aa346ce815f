// The forces of docs/model.md, each a separate testable function: control currents, magnet forces with
// geometric coupling (and optional amplifier saturation), and the auxiliary-bearing contact force.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "model/params.hpp"
#include "model/state.hpp"

namespace whirl {

// Coils in a fixed order: x1 carries 1 − i_x (gap 1 + x), x2 carries 1 + i_x (gap 1 − x); y alike.
enum Coil : int { coil_x1 = 0, coil_x2 = 1, coil_y1 = 2, coil_y2 = 3 };

// Which branch of a piecewise force is in use. Integrators hold it fixed across a step and switch it only
// at located events, so that within a step every force is the smooth extension of one branch.
enum class CoilClip : std::uint8_t { none, low, high };  // low: clipped to 0; high: clipped to i_max
// Packed into one small integer (contact in bit 0, coil k in bits 2k+1 and 2k+2): an integrator builds it
// at every stage, and as a struct of five bytes the compiler assembled it in memory byte by byte and read
// it back as a word, a store-forwarding stall of about 4 ns per right-hand side.
class ForceMode {
 public:
  ForceMode() = default;
  explicit ForceMode(bool contact, const std::array<CoilClip, 4>& coil = {}) {
    set_contact(contact);
    for (int k = 0; k < 4; ++k) set_coil(k, coil[k]);
  }
  bool contact() const { return (bits_ & 1u) != 0; }
  CoilClip coil(int k) const { return static_cast<CoilClip>((bits_ >> (2 * k + 1)) & 3u); }
  void set_contact(bool contact) { bits_ = static_cast<std::uint16_t>((bits_ & ~1u) | (contact ? 1u : 0u)); }
  void set_coil(int k, CoilClip clip) {
    const unsigned shift = 2 * k + 1;
    bits_ = static_cast<std::uint16_t>((bits_ & ~(3u << shift)) | (static_cast<unsigned>(clip) << shift));
  }
  bool operator==(const ForceMode&) const = default;

 private:
  std::uint16_t bits_ = 0;
};

// Kp(τ): p for PD, P1 + P2 cos Ωτ for TVS; the second form takes cos Ωτ when the caller has it.
double proportional_gain(const ControllerGains& gains, double Omega, double tau);
inline double proportional_gain_at(const ControllerGains& gains, double cos_phase) {
  switch (gains.kind) {
    case ControllerKind::pd: return gains.p;
    case ControllerKind::tvs: return gains.P1 + gains.P2 * cos_phase;
  }
  return gains.P1 + gains.P2 * cos_phase;  // not reached: every kind is a case
}

struct ControlCurrents {
  double Kp;   // proportional gain at this τ
  double i_x;  // −(Kp x + d x')
  double i_y;  // −(Kp y + d y')
};
ControlCurrents control_currents(const ControllerGains& gains, double Omega, double tau, const State& s);
inline ControlCurrents control_currents(const ControllerGains& gains, double Kp, const State& s) {
  return {Kp, -(Kp * s[0] + gains.d * s[2]), -(Kp * s[1] + gains.d * s[3])};
}

// The four coil currents 1 − i_x, 1 + i_x, 1 − i_y, 1 + i_y before any clipping.
inline std::array<double, 4> coil_currents(const ControlCurrents& c) {
  return {1.0 - c.i_x, 1.0 + c.i_x, 1.0 - c.i_y, 1.0 + c.i_y};
}

// The branch the actual values select (used to start a trajectory, and by the mode-free rhs).
ForceMode force_mode_at(const RotorParams& rotor, const ControlCurrents& currents, const State& s);

namespace detail {

// Clip a coil current according to its branch; the `none` branch is the unclipped smooth extension.
inline double clipped(double current, CoilClip clip, double i_max) {
  switch (clip) {
    case CoilClip::low: return 0.0;
    case CoilClip::high: return i_max;
    case CoilClip::none: break;
  }
  return current;
}

// ¼ / g² for a gap g: a magnet's force per squared current, F = ¼ (a/g)² = a² · (¼ / g²). It depends on the
// position alone, so its division runs alongside the control law that yields the current a instead of
// after it: the right-hand side is on the critical path of every Runge–Kutta stage.
inline double magnet_weight(double gap) { return 0.25 / (gap * gap); }

}  // namespace detail

// Net magnet force (Fx, Fy) with geometric coupling, coil currents clipped according to `mode`. Inline, as
// the rest of the right-hand side: an integrator evaluates it at every stage.
[[gnu::always_inline]] inline Vec2 magnet_force(const RotorParams& rotor, const ControlCurrents& currents,
                                                const State& s, const ForceMode& mode) {
  const auto raw = coil_currents(currents);
  std::array<double, 4> a;
  for (int k = 0; k < 4; ++k) a[k] = detail::clipped(raw[k], mode.coil(k), rotor.saturation.i_max);
  const double x = s[0], y = s[1];
  const double w1x = detail::magnet_weight(1.0 + x), w2x = detail::magnet_weight(1.0 - x);
  const double w1y = detail::magnet_weight(1.0 + y), w2y = detail::magnet_weight(1.0 - y);
  const double F1x = a[coil_x1] * a[coil_x1] * w1x, F2x = a[coil_x2] * a[coil_x2] * w2x;
  const double F1y = a[coil_y1] * a[coil_y1] * w1y, F2y = a[coil_y2] * a[coil_y2] * w2y;
  return {F2x - F1x + rotor.alpha * x * (F1y + F2y), F2y - F1y + rotor.alpha * y * (F1x + F2x)};
}

// d(Fx, Fy)/d(x, y, x', y') of magnet_force at fixed τ (Kp held), for the variational equations.
Eigen::Matrix<double, 2, 4> magnet_force_jacobian(const RotorParams& rotor, const ControllerGains& gains,
                                                  const ControlCurrents& currents, const State& s,
                                                  const ForceMode& mode);

// Auxiliary-bearing force: penalty normal force Kc·ε along −r̂ and Coulomb friction μKc·ε along −t̂
// (t̂ counter-clockwise), for ε = r − c > 0. With `engaged` the penalty branch is used whatever ε is
// (its smooth extension: an integrator stepping on the contact branch); without it the force is zero.
[[gnu::always_inline]] inline Vec2 contact_force(const RotorParams& rotor, const State& s, bool engaged) {
  if (!engaged) return Vec2::Zero();
  const double x = s[0], y = s[1];
  const double r = std::sqrt(x * x + y * y);
  // Kc ε / r (−x + μy, −y − μx): −Fn r̂ − Ft t̂ with r̂ = (x, y)/r, t̂ = (−y, x)/r.
  const double scale = rotor.Kc * (r - rotor.clearance) / r;
  return {scale * (-x + rotor.mu * y), scale * (-y - rotor.mu * x)};
}
// The physical force: engaged exactly when ε > 0.
Vec2 contact_force(const RotorParams& rotor, const State& s);

// d(Fax, Fay)/d(x, y) of the engaged branch (zero when not engaged).
Eigen::Matrix2d contact_force_jacobian(const RotorParams& rotor, const State& s, bool engaged);

// Penetration depth ε = r − c.
inline double penetration(const RotorParams& rotor, const State& s) { return radius(s) - rotor.clearance; }

}  // namespace whirl
