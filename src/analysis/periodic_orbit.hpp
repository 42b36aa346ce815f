// A periodic orbit as plain data: what Newton shooting (analysis/shooting.hpp) fills — the refined section
// points, the monodromy matrix and its Floquet multipliers — without the steppers that compute it, so that
// results holding an orbit (a classification, a branch point) do not pull in the integrators.
#pragma once

#include <complex>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "integrate/solver.hpp"

namespace whirl {

struct ShootingSettings {
  double residual_tol = 1e-10;  // |Φ_n(P) − P|∞ at convergence
  int max_iterations = 12;
  double max_step = 0.2;  // largest Newton update (∞-norm), a guard against wild first steps
};

template <int N>
struct BasicPeriodicOrbit {  // filled by shoot_orbit (analysis/shooting.hpp)
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  bool converged = false;
  int iterations = 0;                             // Newton updates taken before the accepted residual
  double residual = 0.0;                          // |Φ_n(P) − P|∞ of the last iterate
  int period = 0;                                 // n the map was shot with
  int minimal_period = 0;                         // smallest d | n with P_d = P_0 (to 1e-8)
  std::vector<Vector> points;                     // the n section points, in time order from τ0
  Matrix monodromy = Matrix::Identity();          // ∂Φ_n/∂P at the refined orbit
  std::vector<std::complex<double>> multipliers;  // its eigenvalues, largest modulus first
  double max_multiplier = 0.0;                    // largest |multiplier|
  bool stable() const { return converged && max_multiplier < 1.0; }
  Outcome outcome = Outcome::running;  // struck-stator / diverged / unresolved while shooting
  double end_tau = 0.0;                // where that trajectory stopped (when outcome is not running)
  IntegrationStats stats;
};

using PeriodicOrbit = BasicPeriodicOrbit<4>;

// The order every multiplier list of whirl is in (shooting, arclength branches, the Mathieu chart): decreasing
// modulus; equal moduli (a conjugate pair, ±λ) by decreasing real part, then by decreasing imaginary part, so
// that a listing never depends on the eigen-solver's order: λ = a ± ib lists a + ib first, and +λ before −λ.
void sort_multipliers(std::span<std::complex<double>> multipliers);

// Eigenvalues of a 4 × 4 matrix in that order.
std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::Matrix4d& M);

}  // namespace whirl
