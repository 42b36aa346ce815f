// Newton shooting on the n-fold stroboscopic map: refines a candidate period-n orbit to machine-level
// residual and yields its Floquet multipliers (eigenvalues of the n-period monodromy matrix) and its true
// minimal period. DESIGN §2: every period-n candidate is confirmed this way.
#pragma once

#include <complex>
#include <vector>

#include "integrate/solver.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

struct ShootingSettings {
  double residual_tol = 1e-10;  // |Φ_n(P) − P|∞ at convergence
  int max_iterations = 12;
  double max_step = 0.2;        // largest Newton update (∞-norm), a guard against wild first steps
};

struct PeriodicOrbit {                        // filled by analysis/shooting.cpp
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;                      // |Φ_n(P) − P|∞ of the last iterate
  int period = 0;                             // n the map was shot with
  int minimal_period = 0;                     // smallest d | n with P_d = P_0 (to 1e-8)
  std::vector<State> points;                  // the n section points, in time order from τ0
  Eigen::Matrix4d monodromy = Eigen::Matrix4d::Identity();  // ∂Φ_n/∂P at the refined orbit
  std::vector<std::complex<double>> multipliers;            // its eigenvalues, largest modulus first
  double max_multiplier = 0.0;                // largest |multiplier|
  bool stable() const { return converged && max_multiplier < 1.0; }
  Outcome outcome = Outcome::running;         // struck-stator / diverged while shooting
  IntegrationStats stats;
};

// Shoot the n-fold section map starting at τ0 (a section time) from the guess P.
PeriodicOrbit shoot_periodic_orbit(const RotorSystem& system, double tau0, const State& guess, int n,
                                   const SolverSettings& solver, const ShootingSettings& settings = {});

// Eigenvalues sorted by decreasing modulus (ties by real part, then imaginary) — a deterministic order.
std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::Matrix4d& M);

}  // namespace whirl
