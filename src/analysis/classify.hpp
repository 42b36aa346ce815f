// What kind of response a settled run is (docs/numerics.md): period-n confirmed by Newton shooting, quasi-periodic
// or chaotic decided by the largest Lyapunov exponent, or the core's struck-stator / diverged outcomes.
#pragma once

#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "analysis/lyapunov.hpp"
#include "analysis/periodic_orbit.hpp"
#include "analysis/response_class.hpp"
#include "integrate/stroboscope.hpp"

namespace whirl {

struct ClassifySettings {
  double candidate_tol = 1e-4;        // a period-n candidate: |P_{k+n} − P_k|∞ < candidate_tol · (orbit size)
  double loose_candidate_tol = 1e-2;  // a second, looser guess for orbits still settling
  int max_period = 16;
  double chaos_threshold = 0.01;  // largest exponent per forcing period above which motion is chaotic
  ShootingSettings shooting;
  LyapunovSettings lyapunov;
};

// Quasi-periodic against chaotic (docs/numerics.md, Method table `chaos_threshold`): chaotic when the largest
// Lyapunov exponent per forcing period is above the threshold; an exponent equal to it is quasi-periodic.
inline bool chaotic_exponent(double per_period, double chaos_threshold) { return per_period > chaos_threshold; }

struct Classification {  // filled by analysis/classify.cpp
  ResponseClass response;
  int candidate_period = 0;                                    // what the section points alone suggested (0: none)
  PeriodicOrbit orbit;                                         // the confirmed orbit (converged only for period-n)
  double lyapunov = std::numeric_limits<double>::quiet_NaN();  // per unit τ; NaN when not computed
  std::string evidence;                                        // one sentence: why this class
  IntegrationStats stats;                                      // the cost of shooting and Lyapunov runs
};

// Smallest n ≤ max_period with |P_{k+n} − P_k|∞ < tol for all k, or 0 (the plain clustering test).
int candidate_period(const std::vector<State>& points, double tol, int max_period = 16);

// `solver.step_budget` is the budget of the whole speed: the run's own steps (run.stats) count against it.
Classification classify(const RotorSystem& system, const OrbitRun& run, const SolverSettings& solver,
                        const ClassifySettings& settings = {});

// classify() in its two parts, so that a sweep can hand the second to a worker while its chain goes on:
// the Newton-confirmed periodic trials (and struck-stator / diverged), which return true when they decide
// the class; and, when they do not, the Lyapunov exponent that tells quasi-periodic from chaotic, computed
// from the run's last section point. classify() is classify_periodic() then classify_by_lyapunov().
bool classify_periodic(const RotorSystem& system, const OrbitRun& run, const SolverSettings& solver,
                       const ClassifySettings& settings, Classification& result);
// Returns the integration it cost (also added to result.stats); `spent`: what the speed already took of
// solver.step_budget.
IntegrationStats classify_by_lyapunov(const RotorSystem& system, double tau, const State& start,
                                      const SolverSettings& solver, const ClassifySettings& settings,
                                      Classification& result, const IntegrationStats& spent);

// Why a trajectory stopped unresolved, as evidence: "step budget of N steps exhausted at τ = …" or
// "step size underflow at τ = …", with where it happened (`during`: e.g. "while shooting period-2").
std::string unresolved_evidence(Outcome outcome, double tau, std::int64_t budget, const std::string& during);

// The recorded points converge on the stable orbit `orbit` (shot from the time of the last point): they are
// on it already, or their deviations from it obey its own linearised n-fold map, so they lie in its basin.
bool approaches(const std::vector<State>& points, const PeriodicOrbit& orbit);

}  // namespace whirl
