#include "analysis/shooting.hpp"

#include "integrate/flow.hpp"

namespace whirl {

std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::Matrix4d& M) { return sorted_eigenvalues<4>(M); }

PeriodicOrbit shoot_periodic_orbit(const RotorSystem& system, double tau0, const State& guess, int n,
                                   const SolverSettings& solver, const ShootingSettings& settings) {
  return shoot_orbit(system, tau0, forcing_period(system.Omega()), guess, n, solver, settings);
}

}  // namespace whirl
