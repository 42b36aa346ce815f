// The forces of docs/model.md, each a separate testable function: control currents, magnet forces with
// geometric coupling (and optional amplifier saturation), and the auxiliary-bearing contact force.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "model/params.hpp"
#include "model/state.hpp"

namespace whirl {

// Coils in a fixed order: x1 carries 1 − i_x (gap 1 + x), x2 carries 1 + i_x (gap 1 − x); y alike.
enum Coil : int { coil_x1 = 0, coil_x2 = 1, coil_y1 = 2, coil_y2 = 3 };

// Which branch of a piecewise force is in use. Integrators hold it fixed across a step and switch it only
// at located events, so that within a step every force is the smooth extension of one branch.
enum class CoilClip : std::int8_t { none, low, high };  // low: clipped to 0; high: clipped to i_max
struct ForceMode {
  bool contact = false;
  std::array<CoilClip, 4> coil{CoilClip::none, CoilClip::none, CoilClip::none, CoilClip::none};
};

// Kp(τ): p for PD, P1 + P2 cos Ωτ for TVS; the second form takes cos Ωτ when the caller has it.
double proportional_gain(const ControllerGains& gains, double Omega, double tau);
inline double proportional_gain_at(const ControllerGains& gains, double cos_phase) {
  return gains.kind == ControllerKind::pd ? gains.p : gains.P1 + gains.P2 * cos_phase;
}

struct ControlCurrents {
  double Kp;   // proportional gain at this τ
  double i_x;  // −(Kp x + d x')
  double i_y;  // −(Kp y + d y')
};
ControlCurrents control_currents(const ControllerGains& gains, double Omega, double tau, const State& s);
ControlCurrents control_currents(const ControllerGains& gains, double Kp, const State& s);

// The four coil currents 1 − i_x, 1 + i_x, 1 − i_y, 1 + i_y before any clipping.
std::array<double, 4> coil_currents(const ControlCurrents& currents);

// The branch the actual values select (used to start a trajectory, and by the mode-free rhs).
ForceMode force_mode_at(const RotorParams& rotor, const ControlCurrents& currents, const State& s);

// Net magnet force (Fx, Fy) with geometric coupling, coil currents clipped according to `mode`.
Vec2 magnet_force(const RotorParams& rotor, const ControlCurrents& currents, const State& s, const ForceMode& mode);

// d(Fx, Fy)/d(x, y, x', y') of magnet_force at fixed τ (Kp held), for the variational equations.
Eigen::Matrix<double, 2, 4> magnet_force_jacobian(const RotorParams& rotor, const ControllerGains& gains,
                                                  const ControlCurrents& currents, const State& s,
                                                  const ForceMode& mode);

// Auxiliary-bearing force: penalty normal force Kc·ε along −r̂ and Coulomb friction μKc·ε along −t̂
// (t̂ counter-clockwise), for ε = r − c > 0. With `engaged` the penalty branch is used whatever ε is
// (its smooth extension: an integrator stepping on the contact branch); without it the force is zero.
Vec2 contact_force(const RotorParams& rotor, const State& s, bool engaged);
// The physical force: engaged exactly when ε > 0.
Vec2 contact_force(const RotorParams& rotor, const State& s);

// d(Fax, Fay)/d(x, y) of the engaged branch (zero when not engaged).
Eigen::Matrix2d contact_force_jacobian(const RotorParams& rotor, const State& s, bool engaged);

// Penetration depth ε = r − c.
inline double penetration(const RotorParams& rotor, const State& s) { return radius(s) - rotor.clearance; }

}  // namespace whirl
