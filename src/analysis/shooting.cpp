#include "analysis/shooting.hpp"

#include <algorithm>

#include "integrate/flow.hpp"

namespace whirl {

void sort_multipliers(std::span<std::complex<double>> multipliers) {
  std::sort(multipliers.begin(), multipliers.end(), [](const std::complex<double>& a, const std::complex<double>& b) {
    const double ma = std::abs(a), mb = std::abs(b);
    if (ma != mb) return ma > mb;
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
}

std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::Matrix4d& M) { return sorted_eigenvalues<4>(M); }

PeriodicOrbit shoot_periodic_orbit(const RotorSystem& system, double tau0, const State& guess, int n,
                                   const SolverSettings& solver, const ShootingSettings& settings) {
  return shoot_orbit(system, tau0, forcing_period(system.Omega()), guess, n, solver, settings);
}

}  // namespace whirl
