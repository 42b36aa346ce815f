// The one entry point for integrating a hybrid system: `with_integrator` is the only place where the
// stepper (Dopri5, DOP853 or RK4) and the branch policy (located events, or the physical branch at every
// evaluation when SolverSettings::locate_events is off) are chosen; `flow` is the flow map over a time span,
// optionally with its Jacobian (the monodromy matrix when the span is n forcing periods), for Newton
// shooting, Floquet multipliers and Lyapunov estimates. run_orbit drives the same integrator.
#pragma once

#include <type_traits>

#include <Eigen/Core>

#include "integrate/dop853.hpp"
#include "integrate/dopri5.hpp"
#include "integrate/hybrid_integrator.hpp"
#include "integrate/rk4.hpp"
#include "integrate/solver.hpp"
#include "integrate/variational.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

// Build the integrator the settings ask for, on `system` from (t0, y0), and hand it to `run`, which
// drives it and returns the result. `period` sets the step scale (see HybridIntegrator).
template <HybridSystem System, class Run>
decltype(auto) with_integrator(const System& system, double t0, const typename System::Vector& y0,
                               const SolverSettings& settings, double period, Run&& run) {
  auto drive = [&](const auto& integrated) -> decltype(auto) {
    using Integrated = std::decay_t<decltype(integrated)>;
    if (settings.method == Method::dopri5) {
      HybridIntegrator<Integrated, Dopri5<Integrated>> integrator(integrated, t0, y0, settings, period);
      return run(integrator);
    }
    if (settings.method == Method::dop853) {
      HybridIntegrator<Integrated, Dop853<Integrated>> integrator(integrated, t0, y0, settings, period);
      return run(integrator);
    }
    HybridIntegrator<Integrated, Rk4<Integrated>> integrator(integrated, t0, y0, settings, period);
    return run(integrator);
  };
  if (!settings.locate_events) return drive(PhysicalBranches<System>(system));
  return drive(system);
}

template <HybridSystem System>
struct BasicFlowResult {  // filled by flow() (integrate/flow.hpp)
  using Vector = typename System::Vector;
  using Matrix = Eigen::Matrix<double, System::dim, System::dim>;
  Vector end;                            // state at t0 + duration (or where the trajectory stopped)
  Matrix jacobian = Matrix::Identity();  // ∂end/∂start when requested, else the identity
  Outcome outcome = Outcome::running;
  double end_tau = 0.0;  // t0 + duration unless the trajectory stopped earlier
  IntegrationStats stats;
};

using FlowResult = BasicFlowResult<RotorSystem>;

// The flow of any hybrid System over [t0, t0 + duration], with its variational Jacobian if asked.
template <DifferentiableHybridSystem System>
BasicFlowResult<System> flow(const System& system, double t0, const typename System::Vector& start, double duration,
                             const SolverSettings& settings, double period, bool with_jacobian) {
  BasicFlowResult<System> result;
  auto finish = [&](const auto& integrator) {
    result.outcome = integrator.outcome();
    result.end_tau = result.outcome == Outcome::running ? integrator.t() : integrator.end_tau();
    result.stats = integrator.stats();
  };
  if (with_jacobian) {
    using V = Variational<System>;
    const V variational(system);
    with_integrator(variational, t0, V::pack(start, V::Matrix::Identity()), settings, period, [&](auto& integrator) {
      integrator.advance_to(t0 + duration);
      finish(integrator);
      result.end = V::state(integrator.y());
      result.jacobian = V::matrix(integrator.y());
    });
  } else {
    with_integrator(system, t0, start, settings, period, [&](auto& integrator) {
      integrator.advance_to(t0 + duration);
      finish(integrator);
      result.end = integrator.y();
    });
  }
  return result;
}

// The rotor's flow, with its own forcing period as the step scale.
FlowResult flow(const RotorSystem& system, double tau0, const State& start, double duration,
                const SolverSettings& settings, bool with_jacobian);

// The forcing period 2π/Ω shared by the imbalance and the TVS modulation.
double forcing_period(double Omega);

}  // namespace whirl
