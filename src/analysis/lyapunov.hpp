// Largest Lyapunov exponent of the stroboscopic dynamics by Benettin's method: a reference and a nearby
// trajectory integrated side by side, each with its own located contact events (so the estimate is valid
// across the non-smooth force), the separation renormalised every forcing period.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "integrate/solver.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

struct LyapunovSettings {
  int periods = 200;         // forcing periods averaged over
  int discard_periods = 10;  // let the separation align with the leading direction first
  double separation = 1e-8;  // renormalised separation (∞-norm of the state)
  // An estimate still undecided against the threshold it is compared with (within a factor 2 of it) goes on
  // averaging, doubling its periods up to this many: on a torus the finite-time estimate decays like C/N
  // (the stretching along the torus stays bounded), and at N = 200 that bias alone can reach the threshold.
  int max_periods = 1600;
};

struct LyapunovEstimate {              // filled by analysis/lyapunov.cpp
  double per_tau = 0.0;                // largest exponent per unit nondimensional time τ
  double per_period = 0.0;             // the same per forcing period 2π/Ω (the map's exponent)
  int periods = 0;                     // periods actually averaged (fewer if a trajectory stopped)
  Outcome outcome = Outcome::running;  // how a trajectory that stopped early ended (rotor version only)
  double end_tau = 0.0;                // and where
  IntegrationStats stats;
};

// The band around a threshold in which an estimate per period is undecided: within a factor 2 of it.
// A threshold that is not positive and finite decides nothing (the estimate is never extended).
inline bool undecided_against(double per_period, double threshold) {
  return threshold > 0.0 && std::isfinite(threshold) && per_period > 0.5 * threshold && per_period < 2.0 * threshold;
}

// Benettin's estimate for any map: `advance(k, state, next)` moves a state over forcing period k and returns
// false if the trajectory stopped (struck the stator). The rotor's version below and tests of other
// systems (the forced Duffing oscillator) share this one estimator. Averaged over settings.periods; while
// the estimate is undecided against `threshold` the same run goes on, doubling the periods averaged, up to
// settings.max_periods (so an estimate decided at settings.periods is the plain one).
template <class Vector, class Advance>
LyapunovEstimate benettin(Advance&& advance, const Vector& start, const Vector& direction, double period,
                          const LyapunovSettings& settings,
                          double threshold = std::numeric_limits<double>::quiet_NaN()) {
  LyapunovEstimate estimate;
  Vector reference = start;
  Vector neighbour = start + (settings.separation / direction.cwiseAbs().maxCoeff()) * direction;
  Vector a, b;
  double sum = 0.0;
  int averaged = settings.periods;
  int total = settings.discard_periods + averaged;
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
    if (k + 1 == total && estimate.periods > 0 && averaged < settings.max_periods &&
        undecided_against(sum / estimate.periods, threshold)) {
      averaged = std::min(2 * averaged, settings.max_periods);
      total = settings.discard_periods + averaged;
    }
  }
  if (estimate.periods > 0) {
    estimate.per_period = sum / estimate.periods;
    estimate.per_tau = estimate.per_period / period;
  }
  return estimate;
}

// `threshold`: the chaos threshold per period the estimate will be compared with (see benettin); NaN: none.
LyapunovEstimate largest_lyapunov(const RotorSystem& system, double tau0, const State& start,
                                  const SolverSettings& solver, const LyapunovSettings& settings = {},
                                  double threshold = std::numeric_limits<double>::quiet_NaN());

}  // namespace whirl
