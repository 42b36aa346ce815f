#include "model/rhs.hpp"

#include <cmath>

namespace whirl {

State derivative(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau, const State& s,
                 const ForceMode& mode) {
  // One phase for the imbalance and the TVS gain: cos and sin of the same argument fuse into one sincos.
  return derivative(rotor, gains, Omega, forcing_phase(Omega, tau), s, mode);
}

State derivative(const RotorParams& rotor, const ControllerGains& gains, double Omega, const ForcingPhase& phase,
                 const State& s, const ForceMode& mode) {
  const double cos_phase = phase.cos, sin_phase = phase.sin;
  const ControlCurrents currents = control_currents(gains, proportional_gain_at(gains, cos_phase), s);
  const Vec2 magnet = magnet_force(rotor, currents, s, mode);
  const Vec2 contact = contact_force(rotor, s, mode.contact);
  const double imbalance = rotor.U * Omega * Omega;
  State ds;
  ds[0] = s[2];
  ds[1] = s[3];
  ds[2] = magnet[0] + contact[0] + imbalance * cos_phase;
  ds[3] = magnet[1] + contact[1] + imbalance * sin_phase - rotor.W;
  return ds;
}

State derivative(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau, const State& s) {
  const ForceMode mode = force_mode_at(rotor, control_currents(gains, Omega, tau, s), s);
  return derivative(rotor, gains, Omega, tau, s, mode);
}

namespace {

Eigen::Matrix4d jacobian_of(const RotorParams& rotor, const ControllerGains& gains, const ControlCurrents& currents,
                            const State& s, const ForceMode& mode) {
  Eigen::Matrix4d J = Eigen::Matrix4d::Zero();
  J(0, 2) = 1.0;
  J(1, 3) = 1.0;
  J.bottomRows<2>() = magnet_force_jacobian(rotor, gains, currents, s, mode);
  J.block<2, 2>(2, 0) += contact_force_jacobian(rotor, s, mode.contact);
  return J;
}

}  // namespace

Eigen::Matrix4d jacobian(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau,
                         const State& s, const ForceMode& mode) {
  return jacobian_of(rotor, gains, control_currents(gains, Omega, tau, s), s, mode);
}

Eigen::Matrix4d jacobian(const RotorParams& rotor, const ControllerGains& gains, const ForcingPhase& phase,
                         const State& s, const ForceMode& mode) {
  return jacobian_of(rotor, gains, control_currents(gains, proportional_gain_at(gains, phase.cos), s), s, mode);
}

}  // namespace whirl
