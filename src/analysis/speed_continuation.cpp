#include "analysis/speed_continuation.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "analysis/classify.hpp"
#include "analysis/shooting.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

State predict_orbit_point(const std::vector<PeriodicAnchor>& anchors, double Omega) {
  const PeriodicAnchor& last = anchors.back();
  if (anchors.size() < 2) return last.point;
  const PeriodicAnchor& before = anchors[anchors.size() - 2];
  if (before.period != last.period || before.Omega == last.Omega) return last.point;
  return last.point + (last.point - before.point) * ((Omega - last.Omega) / (last.Omega - before.Omega));
}

namespace {

// A run from `start` at τ = 0 over `periods` forcing periods with no transient: section points from τ_1 on.
OrbitRun record(const RotorParams& rotor, const ControllerGains& gains, double Omega, const State& start, int periods,
                int samples_per_period, const SimulationSettings& simulation) {
  SimulationSettings settings = simulation;
  settings.initial_state = start;
  settings.transient_periods = 0;
  settings.min_transient_periods = 0;
  settings.section_points = periods;
  settings.samples_per_period = samples_per_period;
  return run_orbit(rotor, gains, Omega, settings);
}

}  // namespace

ContinuedShot shoot_continued_orbit(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                    const std::vector<PeriodicAnchor>& anchors, const SweepSettings& settings) {
  ContinuedShot shot;
  const SimulationSettings& simulation = settings.simulation;
  // Anchors are section points at τ ≡ 0 that the chain restarts from at τ = 0: only a zero phase lines up.
  if (anchors.empty() || simulation.section_phase != 0.0 || simulation.section_points < 1) return shot;
  const RotorSystem system(rotor, gains, Omega);
  const SolverSettings& solver = simulation.solver;
  const ShootingSettings& shooting = settings.classify.shooting;
  // Every integration here spends the speed's step budget; an attempt that runs out is simply not accepted.
  const State guess = predict_orbit_point(anchors, Omega);
  shot.orbit = shoot_periodic_orbit(system, 0.0, guess, anchors.back().period, solver, shooting);
  shot.spent += shot.orbit.stats;
  if (shot.orbit.converged && shot.orbit.minimal_period < shot.orbit.period) {
    shot.orbit = shoot_periodic_orbit(system, 0.0, shot.orbit.points.front(), shot.orbit.minimal_period,
                                      with_budget_left(solver, shot.spent), shooting);
    shot.spent += shot.orbit.stats;
  }
  shot.usable = shot.orbit.stable();
  return shot;
}

PeriodicAnchor anchor_of(double Omega, const ContinuedShot& shot) {
  return PeriodicAnchor{Omega, shot.orbit.points.front(), shot.orbit.minimal_period};
}

std::optional<SpeedResult> confirm_continued_orbit(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                                   const State& previous, double previous_Omega,
                                                   const ContinuedShot& shot, const SweepSettings& settings,
                                                   IntegrationStats& spent) {
  if (!shot.usable) return std::nullopt;
  const SimulationSettings& simulation = settings.simulation;
  auto budgeted = [&]() {
    SimulationSettings left = simulation;
    left.solver = with_budget_left(simulation.solver, spent);
    return left;
  };
  const PeriodicOrbit& orbit = shot.orbit;
  const int n = orbit.minimal_period;

  // Basin: the simulation would start from `previous`; its first periods must already be converging on
  // this orbit at its own multipliers. The record ends at a multiple of n, on the orbit's first point.
  const int approach_periods = n * (settings.continuation_pairs + 1);
  const OrbitRun approach = record(rotor, gains, Omega, previous, approach_periods, 0, budgeted());
  spent += approach.stats;
  if (approach.outcome != Outcome::running || static_cast<int>(approach.section.size()) != approach_periods ||
      !approaches(approach.section, orbit))
    return std::nullopt;

  // The orbit's own periods: one cycle for its contact statistics, or the whole record when the time
  // series is kept (spectra need it).
  const int recorded = settings.keep_series ? simulation.section_points : n;
  const OrbitRun cycle = record(rotor, gains, Omega, orbit.points.front(), recorded,
                                settings.keep_series ? simulation.samples_per_period : 0, budgeted());
  spent += cycle.stats;
  if (cycle.outcome != Outcome::running) return std::nullopt;

  SpeedResult result;
  result.Omega = Omega;
  Classification& c = result.classification;
  c.response = {ResponseKind::periodic, n};
  c.candidate_period = n;
  std::ostringstream evidence;
  evidence << "continued from Ω = " << std::setprecision(6) << previous_Omega << ": Newton-refined period-" << n
           << " orbit (residual " << std::scientific << std::setprecision(2) << orbit.residual << " after "
           << orbit.iterations << " iterations), stable: |multiplier| " << std::defaultfloat << std::setprecision(6)
           << orbit.max_multiplier << "; the previous attractor approaches it over " << approach_periods << " periods";
  c.evidence = evidence.str();
  c.stats = orbit.stats;
  c.orbit = orbit;
  // Section k (from τ_1 on) of a run started on the orbit's first point is the orbit's point k mod n.
  result.section.reserve(simulation.section_points);
  for (int k = 1; k <= simulation.section_points; ++k) result.section.push_back(c.orbit.points[k % n]);
  result.series_tau = cycle.series_tau;
  result.series = cycle.series;
  result.max_radius = cycle.max_radius;
  result.contact_fraction = cycle.contact_fraction;
  result.transient_periods = approach_periods;
  result.settled = true;
  result.end_tau = std::numeric_limits<double>::quiet_NaN();
  result.final_state = c.orbit.points.front();
  result.stats = spent;
  return result;
}

std::optional<SpeedResult> continue_periodic_speed(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                                   const State& previous, const std::vector<PeriodicAnchor>& anchors,
                                                   const SweepSettings& settings, IntegrationStats& spent) {
  if (anchors.empty()) return std::nullopt;
  const ContinuedShot shot = shoot_continued_orbit(rotor, gains, Omega, anchors, settings);
  IntegrationStats total = spent;
  total += shot.spent;
  auto result = confirm_continued_orbit(rotor, gains, Omega, previous, anchors.back().Omega, shot, settings, total);
  spent = total;
  return result;
}

}  // namespace whirl
