#include "analysis/stability.hpp"

#include <algorithm>
#include <chrono>
#include <numbers>

#include "analysis/onset.hpp"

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

StabilityPass stability_pass(const RotorParams& rotor, const ControllerGains& gains, const ChainResult& chain,
                             const StabilitySettings& settings) {
  const auto started = std::chrono::steady_clock::now();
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
  const double range_end = chain.speeds.back().Omega;
  pass.end_Omega = onset.found ? std::min(range_end, onset.first_grid + settings.beyond_onset) : range_end;
  pass.branch = continue_period_one(rotor, gains, start->Omega, start->classification.orbit.points.front(),
                                    pass.end_Omega, settings.continuation);
  pass.stats = pass.branch.stats;
  pass.bifurcations =
      branch_bifurcations(rotor, gains, pass.branch, settings.continuation, settings.crossing, pass.stats);
  if (pass.branch.stop == BranchStop::not_converged && !pass.branch.points.empty()) {
    const BranchPoint& last = pass.branch.points.back();
    for (const auto& m : last.multipliers) {
      if (std::abs(m.imag()) > settings.crossing.imag_tol * std::abs(m) || std::abs(m - 1.0) > settings.fold_tol)
        continue;
      Bifurcation fold;
      fold.Omega = last.Omega;
      fold.type = BifurcationType::fold;
      fold.multiplier = m;
      fold.angle = 0.0;
      fold.bracket = std::abs(pass.branch.stop_Omega - last.Omega);
      fold.at_branch_end = true;
      pass.bifurcations.push_back(fold);
      break;
    }
  }
  pass.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return pass;
}

}  // namespace whirl
