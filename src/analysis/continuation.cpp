#include "analysis/continuation.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/shooting.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

const char* to_string(BranchStop stop) {
  switch (stop) {
    case BranchStop::reached_end: return "reached-end";
    case BranchStop::not_converged: return "not-converged";
    case BranchStop::struck_stator: return "struck-stator";
    case BranchStop::diverged: return "diverged";
  }
  return "?";
}

BranchShot shoot_branch_point(const RotorParams& rotor, const ControllerGains& gains, double Omega, const State& guess,
                              const ContinuationSettings& settings, IntegrationStats& stats) {
  const RotorSystem system(rotor, gains, Omega);
  const double tau0 = settings.section_phase / Omega;
  const PeriodicOrbit orbit = shoot_periodic_orbit(system, tau0, guess, 1, settings.solver, settings.shooting);
  stats += orbit.stats;
  BranchShot shot;
  shot.outcome = orbit.outcome;
  shot.converged = orbit.converged;
  if (!orbit.converged) return shot;
  shot.point.Omega = Omega;
  shot.point.point = orbit.points.front();
  shot.point.multipliers = orbit.multipliers;
  shot.point.max_multiplier = orbit.max_multiplier;
  shot.point.stable = orbit.max_multiplier < 1.0;
  shot.point.iterations = orbit.iterations;
  return shot;
}

PeriodOneBranch continue_period_one(const RotorParams& rotor, const ControllerGains& gains, double Omega_start,
                                    const State& start_point, double Omega_end, const ContinuationSettings& settings) {
  PeriodOneBranch branch;
  const double direction = Omega_end >= Omega_start ? 1.0 : -1.0;
  BranchShot first = shoot_branch_point(rotor, gains, Omega_start, start_point, settings, branch.stats);
  if (!first.converged) {
    branch.stop = first.outcome == Outcome::struck_stator ? BranchStop::struck_stator
                  : first.outcome == Outcome::diverged    ? BranchStop::diverged
                                                          : BranchStop::not_converged;
    branch.stop_Omega = Omega_start;
    return branch;
  }
  branch.points.push_back(first.point);
  double step = std::min(settings.initial_step, settings.max_step);
  Outcome last_failure = Outcome::running;
  while (direction * (Omega_end - branch.points.back().Omega) > 1e-12) {
    const BranchPoint& last = branch.points.back();
    double Omega = last.Omega + direction * step;
    // Land exactly on Ω_end rather than leave a sliver.
    if (direction * (Omega - Omega_end) > -0.25 * step) Omega = Omega_end;
    const double h = Omega - last.Omega;
    State predicted = last.point;
    if (branch.points.size() >= 2) {
      const BranchPoint& before = branch.points[branch.points.size() - 2];
      predicted += (last.point - before.point) * (h / (last.Omega - before.Omega));
    }
    const BranchShot shot = shoot_branch_point(rotor, gains, Omega, predicted, settings, branch.stats);
    const bool accepted =
        shot.converged && (shot.point.point - predicted).cwiseAbs().maxCoeff() <= settings.max_correction;
    if (!accepted) {
      last_failure = shot.outcome;
      step *= 0.5;
      // A step that no longer moves Ω ends the branch as surely as min_step (which may be 0).
      if (step < settings.min_step || last.Omega + direction * step == last.Omega) {
        branch.stop = last_failure == Outcome::struck_stator ? BranchStop::struck_stator
                      : last_failure == Outcome::diverged    ? BranchStop::diverged
                                                             : BranchStop::not_converged;
        branch.stop_Omega = Omega;
        return branch;
      }
      continue;
    }
    branch.points.push_back(shot.point);
    if (shot.point.iterations <= settings.easy_iterations)
      step = std::min(settings.max_step, 1.5 * step);
    else if (shot.point.iterations >= settings.hard_iterations)
      step = std::max(settings.min_step, 0.6 * step);
  }
  branch.stop = BranchStop::reached_end;
  branch.stop_Omega = Omega_end;
  return branch;
}

}  // namespace whirl
