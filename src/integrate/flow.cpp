#include "integrate/flow.hpp"

#include <numbers>

namespace whirl {

double forcing_period(double Omega) { return 2.0 * std::numbers::pi / Omega; }

FlowResult flow(const RotorSystem& system, double tau0, const State& start, double duration,
                const SolverSettings& settings, bool with_jacobian) {
  return flow<RotorSystem>(system, tau0, start, duration, settings, forcing_period(system.Omega()), with_jacobian);
}

}  // namespace whirl
