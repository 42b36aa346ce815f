// The paper's equations of motion (docs/model.md), written once and used by every integrator and analysis.
#pragma once

#include <Eigen/Core>

#include "model/forces.hpp"
#include "model/forcing.hpp"
#include "model/params.hpp"
#include "model/state.hpp"

namespace whirl {

// s' on a given force branch (what an integrator evaluates inside a step).
State derivative(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau, const State& s,
                 const ForceMode& mode);
// The same at a time whose forcing phase is already known (an integrator's stage, see forcing.hpp).
State derivative(const RotorParams& rotor, const ControllerGains& gains, double Omega, const ForcingPhase& phase,
                 const State& s, const ForceMode& mode);

// s' on the branch the state itself selects (the physical right-hand side).
State derivative(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau, const State& s);

// ∂s'/∂s on a given branch, for the variational equations Φ' = J Φ.
Eigen::Matrix4d jacobian(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau,
                         const State& s, const ForceMode& mode);
Eigen::Matrix4d jacobian(const RotorParams& rotor, const ControllerGains& gains, const ForcingPhase& phase,
                         const State& s, const ForceMode& mode);

}  // namespace whirl
