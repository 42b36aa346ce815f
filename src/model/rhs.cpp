#include "model/rhs.hpp"

#include <cmath>

namespace whirl {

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
  J.block<2, 2>(2, 0) += contact_force_jacobian(rotor, s, mode.contact());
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
