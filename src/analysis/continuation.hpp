// Natural-parameter continuation of the period-1 orbit in Ω (the synchronous branch, stable or not): each
// speed is Newton-shot on the one-period section map from a secant prediction of the previous two, with an
// adaptive step in Ω. It follows the branch past the onset, where the sweep (which only sees attractors)
// jumps away, so the report can draw the unstable part dashed and the stability pass can bracket the
// multiplier crossing.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "analysis/periodic_orbit.hpp"
#include "integrate/solver.hpp"
#include "model/params.hpp"
#include "model/state.hpp"

namespace whirl {

struct ContinuationSettings {
  double initial_step = 0.004;   // first |ΔΩ|
  double min_step = 1e-4;        // give up (not-converged) when the step must shrink below this
  double max_step = 0.01;        // the branch is sampled at least this finely
  int easy_iterations = 3;       // Newton converged in at most this many updates: grow the step
  int hard_iterations = 6;       // … in at least this many: shrink it
  double max_correction = 0.05;  // |P − predicted|∞ above this is taken as a jump to another branch
  double section_phase = 0.0;    // φ: section times τ_k = (2πk + φ)/Ω
  SolverSettings solver;
  ShootingSettings shooting;
};

struct BranchPoint {  // filled by analysis/continuation.cpp, one per speed
  double Omega = 0.0;
  State point = State::Zero();                    // the period-1 section point at τ = φ/Ω
  std::vector<std::complex<double>> multipliers;  // Floquet multipliers, largest modulus first
  double max_multiplier = 0.0;                    // largest |multiplier|
  bool stable = false;                            // max_multiplier < 1
  int iterations = 0;                             // Newton updates this speed took
};

enum class BranchStop { reached_end, not_converged, struck_stator, diverged };
const char* to_string(BranchStop stop);

struct PeriodOneBranch {            // filled by analysis/continuation.cpp
  std::vector<BranchPoint> points;  // in the order walked (Ω_start first)
  BranchStop stop = BranchStop::reached_end;
  double stop_Omega = 0.0;  // the speed that could not be reached (= Ω_end if reached)
  IntegrationStats stats;   // cost of every shooting, accepted or not
};

// Shoot the period-1 orbit at one speed from a guess. `outcome` tells a strike from a Newton failure.
struct BranchShot {
  bool converged = false;
  Outcome outcome = Outcome::running;
  BranchPoint point;
};
BranchShot shoot_branch_point(const RotorParams& rotor, const ControllerGains& gains, double Omega, const State& guess,
                              const ContinuationSettings& settings, IntegrationStats& stats);

// Continue the period-1 orbit from (Ω_start, start_point) — a point on the orbit at the section phase — to
// Ω_end (above or below Ω_start). Stops at Ω_end, when Newton fails at the smallest step, or when every
// nearby shooting trajectory reaches the pole face.
PeriodOneBranch continue_period_one(const RotorParams& rotor, const ControllerGains& gains, double Omega_start,
                                    const State& start_point, double Omega_end,
                                    const ContinuationSettings& settings = {});

}  // namespace whirl
