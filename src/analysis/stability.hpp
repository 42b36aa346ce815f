// Where a periodic orbit loses (or regains) stability and how: along a branch of Newton-shot orbits, each
// place where the largest |Floquet multiplier| crosses 1 is bracketed, bisected in the parameter by
// re-shooting, and typed from the multipliers that cross — period doubling (a real one through −1),
// Neimark–Sacker (a complex pair; its angle is the rotation of the new torus), fold (a real one through +1).
// The stability pass runs this for one controller: from a sweep chain's last stable synchronous speed below
// the onset, continue the period-1 branch past the onset by pseudo-arclength and locate its bifurcations.
#pragma once

#include <cmath>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "analysis/arclength_branch.hpp"
#include "analysis/bifurcation.hpp"
#include "analysis/continuation.hpp"
#include "analysis/sweep.hpp"

namespace whirl {

// One side of a crossing: a converged orbit at a parameter value.
template <class Point>
struct FloquetSample {
  double parameter = 0.0;
  Point point;
  std::vector<std::complex<double>> multipliers;  // largest modulus first
  double max_multiplier() const { return std::abs(multipliers.front()); }
};

struct CrossingSettings {
  double tol = 1e-5;       // bisect until the bracket is narrower than this
  double imag_tol = 1e-9;  // |Im μ| below this (relative to |μ|) counts as a real multiplier
};

// Type the crossing from a bracket [a, b] (parameters in either order, max |μ| on opposite sides of 1).
// `steps` and the bracket width go into the result.
Bifurcation type_crossing(double a, const std::vector<std::complex<double>>& at_a, double b,
                          const std::vector<std::complex<double>>& at_b, bool losing_stability,
                          const CrossingSettings& settings = {});

// Bisect a bracket whose ends straddle |μ|max = 1. `shoot(parameter, guess)` returns the orbit at the
// parameter as std::optional<FloquetSample<Point>>; the guess interpolates the bracket's orbits linearly.
// A midpoint that does not converge ends the bisection early (the bracket says how far it got).
template <class Point, class Shoot>
Bifurcation locate_crossing(FloquetSample<Point> a, FloquetSample<Point> b, Shoot&& shoot,
                            const CrossingSettings& settings = {}) {
  const bool losing = a.max_multiplier() < 1.0;  // walking from a to b loses stability
  int steps = 0;
  while (std::abs(b.parameter - a.parameter) > settings.tol) {
    const double mid = 0.5 * (a.parameter + b.parameter);
    const double t = (mid - a.parameter) / (b.parameter - a.parameter);
    const Point guess = a.point + t * (b.point - a.point);
    std::optional<FloquetSample<Point>> m = shoot(mid, guess);
    if (!m) break;
    ++steps;
    ((m->max_multiplier() < 1.0) == (a.max_multiplier() < 1.0) ? a : b) = std::move(*m);
  }
  Bifurcation result = type_crossing(a.parameter, a.multipliers, b.parameter, b.multipliers, losing, settings);
  result.bisection_steps = steps;
  return result;
}

// Every crossing of |μ|max = 1 between consecutive samples of a branch, located and typed.
template <class Point, class Shoot>
std::vector<Bifurcation> locate_bifurcations(const std::vector<FloquetSample<Point>>& branch, Shoot&& shoot,
                                             const CrossingSettings& settings = {}) {
  std::vector<Bifurcation> found;
  for (std::size_t i = 1; i < branch.size(); ++i)
    if ((branch[i - 1].max_multiplier() < 1.0) != (branch[i].max_multiplier() < 1.0))
      found.push_back(locate_crossing(branch[i - 1], branch[i], shoot, settings));
  return found;
}

// The rotor's period-1 branch (from continue_period_one) as samples, and its bifurcations in Ω.
std::vector<Bifurcation> branch_bifurcations(const RotorParams& rotor, const ControllerGains& gains,
                                             const PeriodOneBranch& branch, const ContinuationSettings& continuation,
                                             const CrossingSettings& crossing, IntegrationStats& stats);

// The same along a sweep chain's per-speed multipliers: consecutive speeds whose confirmed period-1 orbits
// lie on opposite sides of |μ| = 1 (rare in a sweep, which records attractors, but cheap to check).
std::vector<Bifurcation> chain_bifurcations(const RotorParams& rotor, const ChainResult& chain,
                                            const ContinuationSettings& continuation, const CrossingSettings& crossing,
                                            IntegrationStats& stats);

struct StabilitySettings {
  ContinuationSettings continuation;  // solver and section phase (the sweep's); natural continuation's steps
  CrossingSettings crossing;
  ArclengthSettings arc = [] {
    ArclengthSettings a;
    a.initial_step = 0.004;
    a.max_step = 0.02;  // in (x, Ω): the branch is drawn from these points
    a.max_points = 150;
    a.max_multiplier = 50.0;  // the unstable part is followed until |μ|max passes this
    return a;
  }();
  double beyond_onset = 0.1;  // continue to the sweep's first unsynchronous speed + this (or the range end)
  int doubled_points = 40;    // at most this many points on each period-2 branch off a period doubling
};

struct ContinuedBranch {            // filled by analysis/stability.cpp: one branch of the pass
  int period = 1;                   // n of the n-fold map: 1, or 2 off a period doubling
  std::vector<BranchPoint> points;  // in the order walked along the arc (Ω may turn back at a fold)
  ArcStop stop = ArcStop::reached_end;
  double stop_Omega = 0.0;  // where the arc stopped: the end of the Ω range it left, else its last point
};

struct StabilityPass {                    // filled by analysis/stability.cpp, one per controller chain
  bool ran = false;                       // false: no stable synchronous speed to start from
  double start_Omega = 0.0;               // the chain speed the branch was continued from
  double end_Omega = 0.0;                 // the requested end of the continuation
  ContinuedBranch branch;                 // the period-1 branch by arclength, stable and unstable parts
  std::vector<ContinuedBranch> doubled;   // period-2 branches, one from each period doubling of `branch`
  std::vector<Bifurcation> bifurcations;  // along the period-1 branch, in arc order
  IntegrationStats stats;                 // continuation + bisection + doubled branches
  double seconds = 0.0;                   // wall time
};

// The whole pass for one controller, from an ascending-Ω chain (up or down sweep): from the last stable
// synchronous speed below the grid onset, continue the period-1 orbit by pseudo-arclength up to
// min(onset + beyond_onset, range end) — through folds, along the unstable parts — and type every crossing
// of |μ|max = 1 on it (bisected along the arc to settings.crossing.tol), every fold, and every period
// doubling (a real multiplier through −1, also where the orbit is already unstable); from each period
// doubling follow the period-2 branch (the 2T map from x + ε·v₋₁). The chain's orbit points lie on its
// section, so settings.continuation.section_phase must be the sweep's section_phase.
StabilityPass stability_pass(const RotorParams& rotor, const ControllerGains& gains, const ChainResult& chain,
                             const StabilitySettings& settings = {});

}  // namespace whirl
