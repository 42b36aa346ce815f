// Newton shooting on the n-fold stroboscopic map: refines a candidate period-n orbit to machine-level
// residual and yields its Floquet multipliers (eigenvalues of the n-period monodromy matrix, integrated as
// variational equations alongside the state) and its true minimal period. docs/numerics.md: every period-n
// candidate is confirmed this way. The shooting is generic over any periodically forced System with the
// hybrid-integrator interface plus `jacobian(t, y, mode)`, so that oscillators with known answers test the
// very code the rotor runs through.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "analysis/periodic_orbit.hpp"
#include "base/check.hpp"
#include "integrate/flow.hpp"
#include "integrate/solver.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

// Eigenvalues in the multipliers' order (sort_multipliers, analysis/periodic_orbit.hpp).
template <int N>
std::vector<std::complex<double>> sorted_eigenvalues(const Eigen::Matrix<double, N, N>& M) {
  Eigen::EigenSolver<Eigen::Matrix<double, N, N>> solver(M, false);
  std::vector<std::complex<double>> values(solver.eigenvalues().data(), solver.eigenvalues().data() + N);
  sort_multipliers(values);
  return values;
}

// Shoot the n-fold section map of a System forced with `period`, starting at t0 (a section time) from the
// guess P: Newton on Φ_n(P) − P with the chained per-period variational Jacobians.
template <class System>
BasicPeriodicOrbit<System::dim> shoot_orbit(const System& system, double t0, double period,
                                            const typename System::Vector& guess, int n, const SolverSettings& solver,
                                            const ShootingSettings& settings = {}) {
  constexpr int N = System::dim;
  using Orbit = BasicPeriodicOrbit<N>;
  using Vector = typename Orbit::Vector;
  using Matrix = typename Orbit::Matrix;
  Orbit orbit;
  orbit.period = n;
  Vector P = guess;
  std::vector<Vector> points;
  Matrix monodromy = Matrix::Identity();
  for (int iteration = 0; iteration <= settings.max_iterations; ++iteration) {
    points.clear();
    monodromy = Matrix::Identity();
    Vector s = P;
    for (int k = 0; k < n; ++k) {
      points.push_back(s);
      const BasicFlowResult<System> step =
          flow(system, t0 + k * period, s, period, with_budget_left(solver, orbit.stats), period, true);
      orbit.stats += step.stats;
      if (step.outcome != Outcome::running) {
        orbit.outcome = step.outcome;
        orbit.end_tau = step.end_tau;
        orbit.iterations = iteration;
        return orbit;
      }
      monodromy = step.jacobian * monodromy;
      s = step.end;
    }
    const Vector residual = s - P;
    orbit.residual = residual.cwiseAbs().maxCoeff();
    orbit.iterations = iteration;
    if (orbit.residual < settings.residual_tol) {
      orbit.converged = true;
      break;
    }
    if (iteration == settings.max_iterations || !std::isfinite(orbit.residual)) break;
    Vector update = (monodromy - Matrix::Identity()).fullPivLu().solve(-residual);
    const double size = update.cwiseAbs().maxCoeff();
    if (!std::isfinite(size)) break;
    if (size > settings.max_step) update *= settings.max_step / size;
    WHIRL_DEBUG_ASSERT(update.cwiseAbs().maxCoeff() <= settings.max_step * (1 + 1e-12),
                       "a Newton update beyond its bound");
    P += update;
    WHIRL_DEBUG_ASSERT(P.allFinite(), "a non-finite Newton iterate");
  }
  orbit.points = points;
  orbit.monodromy = monodromy;
  orbit.multipliers = sorted_eigenvalues<N>(monodromy);
  orbit.max_multiplier = std::abs(orbit.multipliers.front());
  orbit.minimal_period = n;
  if (orbit.converged) {
    const double scale = 1.0 + P.cwiseAbs().maxCoeff();
    for (int d = 1; d < n; ++d) {
      if (n % d != 0) continue;
      if ((orbit.points[d] - orbit.points[0]).cwiseAbs().maxCoeff() < 1e-8 * scale) {
        orbit.minimal_period = d;
        break;
      }
    }
  }
  return orbit;
}

// The rotor's n-fold section map (forcing period 2π/Ω), from τ0.
PeriodicOrbit shoot_periodic_orbit(const RotorSystem& system, double tau0, const State& guess, int n,
                                   const SolverSettings& solver, const ShootingSettings& settings = {});

}  // namespace whirl
