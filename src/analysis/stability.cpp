#include "analysis/stability.hpp"

#include <algorithm>
#include <numbers>

#include "analysis/arclength.hpp"
#include "analysis/onset.hpp"
#include "analysis/shooting.hpp"
#include "base/stopwatch.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

namespace {

// The strong resonances 1:q (q ≤ 4), where a Neimark–Sacker crossing is degenerate: the multiplier is a
// q-th root of unity. Returns q, or 0 when the angle is not within `tol` of one.
int strong_resonance(double angle, double tol) {
  for (int q = 2; q <= 4; ++q)
    if (std::abs(angle - 2.0 * std::numbers::pi / q) < tol) return q;
  return 0;
}

}  // namespace

Bifurcation type_crossing(double a, const std::vector<std::complex<double>>& at_a, double b,
                          const std::vector<std::complex<double>>& at_b, bool losing_stability,
                          const CrossingSettings& settings) {
  const bool a_unstable = std::abs(at_a.front()) >= 1.0;
  const double p_s = a_unstable ? b : a, p_u = a_unstable ? a : b;
  const auto& stable = a_unstable ? at_b : at_a;
  const auto& unstable = a_unstable ? at_a : at_b;
  // The crossing multiplier: the largest outside the circle (upper half-plane member of a pair), and the
  // stable side's multiplier nearest to it; interpolate both to |μ| = 1.
  std::complex<double> mu_u = unstable.front();
  if (mu_u.imag() < 0.0) mu_u = std::conj(mu_u);
  std::complex<double> mu_s = stable.front();
  for (const auto& m : stable) {
    const std::complex<double> c = m.imag() < 0.0 ? std::conj(m) : m;
    if (std::abs(c - mu_u) < std::abs(mu_s - mu_u)) mu_s = c;
  }
  if (mu_s.imag() < 0.0) mu_s = std::conj(mu_s);
  const double gap = std::abs(mu_u) - std::abs(mu_s);
  const double t = gap > 0.0 ? std::clamp((1.0 - std::abs(mu_s)) / gap, 0.0, 1.0) : 0.5;

  Bifurcation result;
  result.Omega = p_s + t * (p_u - p_s);
  result.multiplier = mu_s + t * (mu_u - mu_s);
  result.angle = std::arg(result.multiplier);
  result.bracket = std::abs(b - a);
  const bool complex_pair = std::abs(mu_u.imag()) > settings.imag_tol * std::abs(mu_u);
  result.type = complex_pair ? BifurcationType::neimark_sacker
                             : (mu_u.real() < 0.0 ? BifurcationType::period_doubling : BifurcationType::fold);
  result.losing_stability = losing_stability;
  if (complex_pair)
    result.strong_resonance = strong_resonance(result.angle, 0.1);
  else
    result.pair_met_on_axis = std::abs(mu_s.imag()) > settings.imag_tol * std::abs(mu_s);
  return result;
}

std::vector<Bifurcation> branch_bifurcations(const RotorParams& rotor, const ControllerGains& gains,
                                             const PeriodOneBranch& branch, const ContinuationSettings& continuation,
                                             const CrossingSettings& crossing, IntegrationStats& stats) {
  std::vector<FloquetSample<State>> samples;
  for (const BranchPoint& p : branch.points) samples.push_back({p.Omega, p.point, p.multipliers});
  auto shoot = [&](double Omega, const State& guess) -> std::optional<FloquetSample<State>> {
    const BranchShot shot = shoot_branch_point(rotor, gains, Omega, guess, continuation, stats);
    if (!shot.converged) return std::nullopt;
    return FloquetSample<State>{Omega, shot.point.point, shot.point.multipliers};
  };
  return locate_bifurcations(samples, shoot, crossing);
}

std::vector<Bifurcation> chain_bifurcations(const RotorParams& rotor, const ChainResult& chain,
                                            const ContinuationSettings& continuation, const CrossingSettings& crossing,
                                            IntegrationStats& stats) {
  std::vector<Bifurcation> found;
  auto period_one = [](const SpeedResult& s) {
    const PeriodicOrbit& o = s.classification.orbit;
    return o.converged && o.period == 1 && !o.points.empty();
  };
  auto shoot = [&](double Omega, const State& guess) -> std::optional<FloquetSample<State>> {
    const BranchShot shot = shoot_branch_point(rotor, chain.spec.gains, Omega, guess, continuation, stats);
    if (!shot.converged) return std::nullopt;
    return FloquetSample<State>{Omega, shot.point.point, shot.point.multipliers};
  };
  for (std::size_t i = 1; i < chain.speeds.size(); ++i) {
    const SpeedResult &a = chain.speeds[i - 1], &b = chain.speeds[i];
    if (!period_one(a) || !period_one(b)) continue;
    const PeriodicOrbit &oa = a.classification.orbit, &ob = b.classification.orbit;
    if ((oa.max_multiplier < 1.0) == (ob.max_multiplier < 1.0)) continue;
    found.push_back(locate_crossing(FloquetSample<State>{a.Omega, oa.points.front(), oa.multipliers},
                                    FloquetSample<State>{b.Omega, ob.points.front(), ob.multipliers}, shoot, crossing));
  }
  return found;
}

namespace {

BranchPoint branch_point(const ArcPoint<4>& p) {
  return BranchPoint{p.p, p.x, p.multipliers, p.max_multiplier, p.stable, p.iterations};
}

ContinuedBranch continued(const RotorArcBranch& arc, double Omega_min, double Omega_max) {
  ContinuedBranch branch;
  branch.period = arc.period;
  for (const ArcPoint<4>& p : arc.points) branch.points.push_back(branch_point(p));
  branch.stop = arc.stop;
  branch.stop_Omega = branch.points.empty() ? Omega_min : branch.points.back().Omega;
  if (arc.stop == ArcStop::reached_end && !branch.points.empty())
    branch.stop_Omega =
        std::abs(branch.stop_Omega - Omega_max) <= std::abs(branch.stop_Omega - Omega_min) ? Omega_max : Omega_min;
  return branch;
}

// A fold or period doubling the arc found: the stability crossing that is the same event, if any.
bool is_a_crossing(const ArcEvent<4>& event, const std::vector<std::pair<std::size_t, Bifurcation>>& crossings,
                   double tol) {
  for (const auto& [segment, b] : crossings)
    if (b.type == event.type && std::abs(b.Omega - event.p) <= tol) return true;
  return false;
}

}  // namespace

StabilityPass stability_pass(const RotorParams& rotor, const ControllerGains& gains, const ChainResult& chain,
                             const StabilitySettings& settings) {
  const Stopwatch clock;
  StabilityPass pass;
  if (chain.speeds.empty()) return pass;
  const Onset onset = onset_on_grid(chain);
  const SpeedResult* start = nullptr;
  for (const SpeedResult& s : chain.speeds) {
    if (onset.found && s.Omega >= onset.first_grid) break;
    if (s.classification.response.synchronous() && s.classification.orbit.stable()) start = &s;
  }
  if (!start) return pass;
  pass.ran = true;
  pass.start_Omega = start->Omega;
  const double range_start = chain.speeds.front().Omega, range_end = chain.speeds.back().Omega;
  pass.end_Omega = onset.found ? std::min(range_end, onset.first_grid + settings.beyond_onset) : range_end;
  // The arc may turn back at a fold: it runs until it leaves [range start, end] or its point budget.
  const double Omega_min = std::min(range_start, pass.start_Omega), Omega_max = pass.end_Omega;

  const auto make = [&](double Omega) { return RotorSystem(rotor, gains, Omega); };
  const auto period = [](double Omega) { return forcing_period(Omega); };
  const SolverSettings& solver = settings.continuation.solver;
  ArclengthSettings arc = settings.arc;
  arc.section_fraction = settings.continuation.section_phase / (2.0 * std::numbers::pi);
  const RotorArcBranch one =
      continue_arclength(make, period, pass.start_Omega, start->classification.orbit.points.front(), 1, true, Omega_min,
                         Omega_max, solver, arc);
  pass.stats = one.stats;
  pass.branch = continued(one, Omega_min, Omega_max);

  // Stability crossings (typed from the bracket's multipliers), then the folds and period doublings the
  // arc found that are not one of them (they happen where the orbit is already unstable); in arc order.
  std::vector<std::pair<std::size_t, Bifurcation>> found;
  for (const ArcCrossing<4>& c :
       stability_crossings(make, period, one, settings.crossing.tol, solver, arc, pass.stats)) {
    Bifurcation b = type_crossing(c.before.p, c.before.multipliers, c.after.p, c.after.multipliers, c.before.stable,
                                  settings.crossing);
    b.bisection_steps = c.steps;
    found.push_back({c.segment, b});
  }
  const double same = 10.0 * std::max(settings.crossing.tol, arc.locate_tol);
  for (const ArcEvent<4>& e : one.events) {
    if (is_a_crossing(e, found, same)) continue;
    Bifurcation b;
    b.Omega = e.p;
    b.type = e.type;
    b.multiplier = e.multiplier.imag() < 0.0 ? std::conj(e.multiplier) : e.multiplier;
    b.angle = std::arg(b.multiplier);
    b.losing_stability = false;
    b.on_unstable_part = true;
    b.bracket = e.bracket;
    found.push_back({e.segment, b});
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
  for (auto& [segment, b] : found) pass.bifurcations.push_back(b);

  // The period-2 branch off each period doubling, from x + ε·v₋₁ on the 2T map.
  ArclengthSettings doubled = arc;
  doubled.max_points = settings.doubled_points;
  for (const ArcEvent<4>& e : one.events) {
    if (e.type != BifurcationType::period_doubling) continue;
    const RotorArcBranch two = switch_to_doubled(make, period, e, 1, 1.0, Omega_min, Omega_max, solver, doubled);
    pass.stats += two.stats;
    if (!two.points.empty()) pass.doubled.push_back(continued(two, Omega_min, Omega_max));
  }
  pass.seconds = clock.seconds();
  return pass;
}

}  // namespace whirl
