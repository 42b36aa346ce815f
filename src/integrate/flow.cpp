#include "integrate/flow.hpp"

#include <numbers>

#include "integrate/dopri5.hpp"
#include "integrate/hybrid_integrator.hpp"
#include "integrate/rk4.hpp"
#include "integrate/variational.hpp"

namespace whirl {

double forcing_period(double Omega) { return 2.0 * std::numbers::pi / Omega; }

namespace {

template <class System, template <class> class Stepper>
FlowResult run(const System& system, double tau0, const typename System::Vector& y0, double duration,
               const SolverSettings& settings, double period) {
  HybridIntegrator<System, Stepper<System>> integrator(system, tau0, y0, settings, period);
  integrator.advance_to(tau0 + duration);
  FlowResult result;
  result.outcome = integrator.outcome();
  result.end_tau = result.outcome == Outcome::running ? integrator.t() : integrator.end_tau();
  result.stats = integrator.stats();
  const auto& y = integrator.y();
  result.end = y.template head<4>();
  if constexpr (System::dim == 20) result.jacobian = VariationalSystem::matrix(y);
  else result.jacobian = Eigen::Matrix4d::Identity();
  return result;
}

}  // namespace

FlowResult flow(const RotorSystem& system, double tau0, const State& start, double duration,
                const SolverSettings& settings, bool with_jacobian) {
  const double period = forcing_period(system.Omega());
  if (with_jacobian) {
    const VariationalSystem variational(system);
    const auto y0 = VariationalSystem::pack(start, Eigen::Matrix4d::Identity());
    return settings.method == Method::dopri5
               ? run<VariationalSystem, Dopri5>(variational, tau0, y0, duration, settings, period)
               : run<VariationalSystem, Rk4>(variational, tau0, y0, duration, settings, period);
  }
  return settings.method == Method::dopri5
             ? run<RotorSystem, Dopri5>(system, tau0, start, duration, settings, period)
             : run<RotorSystem, Rk4>(system, tau0, start, duration, settings, period);
}

}  // namespace whirl
