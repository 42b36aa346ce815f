// The flow map of the rotor system over a time span, optionally with its Jacobian (the monodromy matrix
// when the span is n forcing periods): what Newton shooting, Floquet multipliers and Lyapunov estimates use.
#pragma once

#include <Eigen/Core>

#include "integrate/solver.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

struct FlowResult {          // filled by integrate/flow.cpp
  State end;                 // state at τ0 + duration (or where the trajectory stopped)
  Eigen::Matrix4d jacobian;  // ∂end/∂start (identity-initialised variational state), if requested
  Outcome outcome = Outcome::running;
  double end_tau = 0.0;      // τ reached: τ0 + duration unless the rotor struck the stator or diverged
  IntegrationStats stats;
};

FlowResult flow(const RotorSystem& system, double tau0, const State& start, double duration,
                const SolverSettings& settings, bool with_jacobian);

// The forcing period 2π/Ω shared by the imbalance and the TVS modulation.
double forcing_period(double Omega);

}  // namespace whirl
