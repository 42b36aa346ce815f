#include "analysis/classify.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/shooting.hpp"
#include "base/check.hpp"

namespace whirl {

int candidate_period(const std::vector<State>& points, double tol, int max_period) {
  const int size = static_cast<int>(points.size());
  for (int n = 1; n <= max_period && 2 * n <= size; ++n) {
    bool repeats = true;
    for (int k = 0; k + n < size && repeats; ++k) repeats = (points[k + n] - points[k]).cwiseAbs().maxCoeff() < tol;
    if (repeats) return n;
  }
  return 0;
}

namespace {

double orbit_size(const std::vector<State>& points) {
  double size = 0.0;
  for (const State& p : points) size = std::max(size, p.head<2>().norm());
  return std::max(size, 1e-3);
}

// Distance from a point to the nearest point of an orbit.
double distance_to(const std::vector<State>& orbit, const State& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const State& q : orbit) best = std::min(best, (p - q).cwiseAbs().maxCoeff());
  return best;
}

std::string describe_multiplier(const PeriodicOrbit& orbit) {
  std::ostringstream out;
  out.precision(6);
  const auto& m = orbit.multipliers.front();
  out << "|multiplier| " << orbit.max_multiplier << " (" << m.real() << (m.imag() < 0 ? " - " : " + ")
      << std::abs(m.imag()) << "i)";
  return out.str();
}

}  // namespace

// Deviations obey e_{k+n} ≈ M e_k (M the n-fold monodromy), so they decay at the orbit's multipliers. A
// shrink test alone is fragile when a complex pair sits near the unit circle: the deviation then beats
// slowly and can grow for a while within the record.
bool approaches(const std::vector<State>& points, const PeriodicOrbit& orbit) {
  const int count = static_cast<int>(points.size());
  const int n = orbit.period;
  double worst = 0.0;
  for (const State& p : points) worst = std::max(worst, distance_to(orbit.points, p));
  if (worst < 1e-7) return true;
  // The last record is at the orbit's phase 0 (the orbit was shot from its time); so is every n-th before.
  int pairs = 0;
  for (int i = count - 1; i - n >= 0 && pairs < 8; i -= n, ++pairs) {
    const State before = points[i - n] - orbit.points.front();
    const State after = points[i] - orbit.points.front();
    const State predicted = orbit.monodromy * before;
    if ((after - predicted).cwiseAbs().maxCoeff() > 0.1 * before.cwiseAbs().maxCoeff() + 1e-9) return false;
  }
  return pairs > 0;
}

std::string unresolved_evidence(Outcome outcome, double tau, std::int64_t budget, const std::string& during) {
  std::ostringstream out;
  out.precision(6);
  if (outcome == Outcome::step_budget_exhausted)
    out << "step budget of " << budget << " steps exhausted";
  else
    out << "step size underflow";
  out << " at τ = " << tau;
  if (!during.empty()) out << " " << during;
  return out.str();
}

Classification classify(const RotorSystem& system, const OrbitRun& run, const SolverSettings& solver,
                        const ClassifySettings& settings) {
  Classification result;
  if (!classify_periodic(system, run, solver, settings, result)) {
    IntegrationStats spent = run.stats;
    spent += result.stats;
    classify_by_lyapunov(system, run.section_tau.back(), run.section.back(), solver, settings, result, spent);
  }
  return result;
}

bool classify_periodic(const RotorSystem& system, const OrbitRun& run, const SolverSettings& solver,
                       const ClassifySettings& settings, Classification& result) {
  result = Classification{};
  if (run.outcome == Outcome::struck_stator || run.outcome == Outcome::diverged) {
    result.response = {run.outcome == Outcome::struck_stator ? ResponseKind::struck_stator : ResponseKind::diverged, 0};
    std::ostringstream out;
    out << (run.outcome == Outcome::struck_stator ? "reached |x| or |y| = 0.98" : "state became non-finite")
        << " at τ = " << run.end_tau;
    result.evidence = out.str();
    return true;
  }
  if (unresolved(run.outcome)) {
    result.response = {ResponseKind::unresolved, 0};
    result.evidence = unresolved_evidence(run.outcome, run.end_tau, solver.step_budget, "");
    return true;
  }
  const std::vector<State>& points = run.section;
  WHIRL_ASSERT(!points.empty(), "classify: a running orbit needs section points");
  const double scale = orbit_size(points);
  result.candidate_period = candidate_period(points, settings.candidate_tol * scale, settings.max_period);

  // Period 1 is always tried first, from the mean of the last two points: when the multipliers are near
  // −1 the transient flips sign every period and the mean sits much closer to the fixed point (docs/numerics.md).
  // Then the strict candidate, then a loose one (an orbit whose transient has not yet died out).
  std::vector<int> trials{1};
  const int loose = candidate_period(points, settings.loose_candidate_tol * scale, settings.max_period);
  for (int n : {result.candidate_period, loose, run.settled_period})
    if (n > 1 && std::find(trials.begin(), trials.end(), n) == trials.end()) trials.push_back(n);
  const double tau_last = run.section_tau.back();
  // Each shooting gets what the speed has left of its step budget.
  auto budget_left = [&]() {
    IntegrationStats spent = run.stats;
    spent += result.stats;
    return with_budget_left(solver, spent);
  };
  auto ran_out = [&](const PeriodicOrbit& orbit, int n) {
    if (!unresolved(orbit.outcome)) return false;
    result.response = {ResponseKind::unresolved, 0};
    result.evidence = unresolved_evidence(orbit.outcome, orbit.end_tau, solver.step_budget,
                                          "while shooting a period-" + std::to_string(n) + " orbit");
    return true;
  };
  for (int n : trials) {
    State guess = points.back();
    if (n == 1 && points.size() >= 2) guess = 0.5 * (points.back() + points[points.size() - 2]);
    PeriodicOrbit orbit = shoot_periodic_orbit(system, tau_last, guess, n, budget_left(), settings.shooting);
    result.stats += orbit.stats;
    if (ran_out(orbit, n)) return true;
    if (orbit.converged && orbit.minimal_period < n) {
      // The n-fold orbit is really shorter: shoot its own period for its own multipliers.
      orbit = shoot_periodic_orbit(system, tau_last, orbit.points[0], orbit.minimal_period, budget_left(),
                                   settings.shooting);
      result.stats += orbit.stats;
      if (ran_out(orbit, orbit.period)) return true;
    }
    if (orbit.stable() && approaches(points, orbit)) {
      result.response = {ResponseKind::periodic, orbit.minimal_period};
      std::ostringstream evidence;
      evidence.precision(2);
      evidence << "Newton-refined period-" << orbit.minimal_period << " orbit (residual " << std::scientific
               << orbit.residual << " after " << orbit.iterations << " iterations), stable: ";
      result.evidence = evidence.str() + describe_multiplier(orbit);
      if (result.candidate_period != orbit.minimal_period)
        result.evidence +=
            "; the section points alone suggested " +
            (result.candidate_period ? "period-" + std::to_string(result.candidate_period) : std::string("no period"));
      result.orbit = std::move(orbit);
      return true;
    }
    if (n == trials.back()) result.orbit = std::move(orbit);  // kept for its multipliers if unstable
  }
  return false;
}

IntegrationStats classify_by_lyapunov(const RotorSystem& system, double tau, const State& start,
                                      const SolverSettings& solver, const ClassifySettings& settings,
                                      Classification& result, const IntegrationStats& spent) {
  // No attracting periodic orbit: the largest Lyapunov exponent decides.
  const LyapunovEstimate lyapunov = largest_lyapunov(system, tau, start, with_budget_left(solver, spent),
                                                     settings.lyapunov, settings.chaos_threshold);
  result.stats += lyapunov.stats;
  if (unresolved(lyapunov.outcome)) {
    result.response = {ResponseKind::unresolved, 0};
    result.evidence =
        unresolved_evidence(lyapunov.outcome, lyapunov.end_tau, solver.step_budget, "during the Lyapunov estimate");
    return lyapunov.stats;
  }
  result.lyapunov = lyapunov.per_tau;
  const bool chaotic = chaotic_exponent(lyapunov.per_period, settings.chaos_threshold);
  result.response = {chaotic ? ResponseKind::chaotic : ResponseKind::quasi_periodic, 0};
  std::ostringstream out;
  out.precision(4);
  out << "no stable period-n orbit (n ≤ " << settings.max_period << ") near the section points; largest "
      << "Lyapunov exponent " << lyapunov.per_period << " per period over " << lyapunov.periods << " periods"
      << (chaotic ? " > " : " ≤ ") << settings.chaos_threshold;
  result.evidence = out.str();
  return lyapunov.stats;
}

}  // namespace whirl
