// The paper's equations of motion (docs/model.md), written once and used by every integrator and analysis.
#pragma once

#include <Eigen/Core>

#include "model/forces.hpp"
#include "model/forcing.hpp"
#include "model/params.hpp"
#include "model/state.hpp"

namespace whirl {

// s' on a given force branch at a time whose forcing phase is known (an integrator's stage, see forcing.hpp).
// Forced inline with the forces it sums: an integrator evaluates it at every stage.
[[gnu::always_inline]] inline State derivative(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                               const ForcingPhase& phase, const State& s, const ForceMode& mode) {
  const double cos_phase = phase.cos, sin_phase = phase.sin;
  const ControlCurrents currents = control_currents(gains, proportional_gain_at(gains, cos_phase), s);
  const Vec2 magnet = magnet_force(rotor, currents, s, mode);
  const Vec2 contact = contact_force(rotor, s, mode.contact());
  const double imbalance = rotor.U * Omega * Omega;
  State ds;
  ds[0] = s[2];
  ds[1] = s[3];
  ds[2] = magnet[0] + contact[0] + imbalance * cos_phase;
  ds[3] = magnet[1] + contact[1] + imbalance * sin_phase - rotor.W;
  return ds;
}
// The same at a plain time τ: one phase for the imbalance and the TVS gain (cos and sin of the same
// argument fuse into one sincos).
inline State derivative(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau,
                        const State& s, const ForceMode& mode) {
  return derivative(rotor, gains, Omega, forcing_phase(Omega, tau), s, mode);
}

// s' on the branch the state itself selects (the physical right-hand side).
State derivative(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau, const State& s);

// ∂s'/∂s on a given branch, for the variational equations Φ' = J Φ.
Eigen::Matrix4d jacobian(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau,
                         const State& s, const ForceMode& mode);
Eigen::Matrix4d jacobian(const RotorParams& rotor, const ControllerGains& gains, const ForcingPhase& phase,
                         const State& s, const ForceMode& mode);

}  // namespace whirl
