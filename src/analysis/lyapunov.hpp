// Largest Lyapunov exponent of the stroboscopic dynamics by Benettin's method: a reference and a nearby
// trajectory integrated side by side, each with its own located contact events (so the estimate is valid
// across the non-smooth force), the separation renormalised every forcing period.
#pragma once

#include <cmath>

#include "integrate/solver.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

struct LyapunovSettings {
  int periods = 200;         // forcing periods averaged over
  int discard_periods = 10;  // let the separation align with the leading direction first
  double separation = 1e-8;  // renormalised separation (∞-norm of the state)
};

struct LyapunovEstimate {              // filled by analysis/lyapunov.cpp
  double per_tau = 0.0;                // largest exponent per unit nondimensional time τ
  double per_period = 0.0;             // the same per forcing period 2π/Ω (the map's exponent)
  int periods = 0;                     // periods actually averaged (fewer if a trajectory stopped)
  Outcome outcome = Outcome::running;  // how a trajectory that stopped early ended (rotor version only)
  double end_tau = 0.0;                // and where
  IntegrationStats stats;
};

// Benettin's estimate for any map: `advance(k, state, next)` moves a state over forcing period k and returns
// false if the trajectory stopped (struck the stator). The rotor's version below and tests of other
// systems (the forced Duffing oscillator) share this one estimator.
template <class Vector, class Advance>
LyapunovEstimate benettin(Advance&& advance, const Vector& start, const Vector& direction, double period,
                          const LyapunovSettings& settings) {
  LyapunovEstimate estimate;
  Vector reference = start;
  Vector neighbour = start + (settings.separation / direction.cwiseAbs().maxCoeff()) * direction;
  Vector a, b;
  double sum = 0.0;
  const int total = settings.discard_periods + settings.periods;
  for (int k = 0; k < total; ++k) {
    if (!advance(k, reference, a) || !advance(k, neighbour, b)) break;
    const Vector separation = b - a;
    const double size = separation.cwiseAbs().maxCoeff();
    if (!(size > 0.0) || !std::isfinite(size)) break;
    if (k >= settings.discard_periods) {
      sum += std::log(size / settings.separation);
      ++estimate.periods;
    }
    reference = a;
    neighbour = a + (settings.separation / size) * separation;
  }
  if (estimate.periods > 0) {
    estimate.per_period = sum / estimate.periods;
    estimate.per_tau = estimate.per_period / period;
  }
  return estimate;
}

LyapunovEstimate largest_lyapunov(const RotorSystem& system, double tau0, const State& start,
                                  const SolverSettings& solver, const LyapunovSettings& settings = {});

}  // namespace whirl
