#include "analysis/onset.hpp"

#include "base/bisection.hpp"

namespace whirl {

Onset onset_on_grid(const ChainResult& chain) {
  Onset onset;
  const auto& speeds = chain.speeds;
  // An unresolved speed says nothing about synchronism: it is neither the onset nor its lower bracket.
  const SpeedResult* last_synchronous = nullptr;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const ResponseClass& response = speeds[i].classification.response;
    if (response.kind == ResponseKind::unresolved) continue;
    if (response.synchronous()) {
      last_synchronous = &speeds[i];
      continue;
    }
    onset.found = true;
    onset.first_grid = speeds[i].Omega;
    onset.refined = speeds[i].Omega;
    onset.last_synchronous = last_synchronous ? last_synchronous->Omega : speeds[i].Omega;
    onset.after = response;
    return onset;
  }
  if (last_synchronous)
    onset.last_synchronous = last_synchronous->Omega;
  else if (!speeds.empty())
    onset.last_synchronous = speeds.back().Omega;
  return onset;
}

double bisect_onset(double synchronous_omega, double unsynchronous_omega, double tol,
                    const std::function<bool(double)>& synchronous, int* steps) {
  double lo = synchronous_omega, hi = unsynchronous_omega;
  int count = 0;
  // Bounded (base/bisection.hpp): a tolerance below the doubles' spacing ends, it never loops.
  for (; keep_halving(lo, hi, tol, count); ++count) {
    const double mid = 0.5 * (lo + hi);
    (synchronous(mid) ? lo : hi) = mid;
  }
  if (steps) *steps = count;
  return hi;
}

Onset find_onset(const RotorParams& rotor, const ChainResult& chain, const SweepSettings& settings, double tol) {
  Onset onset = onset_on_grid(chain);
  if (!onset.found || onset.first_grid == onset.last_synchronous) return onset;
  const auto& speeds = chain.speeds;
  std::size_t upper = 0, lower = 0;
  while (speeds[upper].Omega != onset.first_grid) ++upper;
  while (speeds[lower].Omega != onset.last_synchronous) ++lower;
  const SpeedResult& from = chain.spec.direction == Direction::up ? speeds[lower] : speeds[upper];
  const State start = settings.start == ChainStart::continuation ? from.final_state : settings.simulation.initial_state;
  // The chain's own continuation: the midpoints continue the orbit the chain came from, when it had one.
  std::vector<PeriodicAnchor> anchors;
  if (settings.start == ChainStart::continuation) {
    const std::size_t from_index = chain.spec.direction == Direction::up ? lower : upper;
    const std::size_t before_index = chain.spec.direction == Direction::up ? from_index - 1 : from_index + 1;
    if (const auto last = anchor_of(from)) {
      if (before_index < speeds.size())
        if (const auto before = anchor_of(speeds[before_index])) anchors.push_back(*before);
      anchors.push_back(*last);
    }
  }
  // An unresolved midpoint is not an onset: the bracket moves above it.
  auto synchronous = [&](double Omega) {
    const ResponseClass response =
        analyse_speed(rotor, chain.spec.gains, Omega, start, settings, anchors).classification.response;
    return response.synchronous() || response.kind == ResponseKind::unresolved;
  };
  onset.refined = bisect_onset(onset.last_synchronous, onset.first_grid, tol, synchronous, &onset.bisection_steps);
  return onset;
}

std::vector<RegimeInterval> regime_intervals(const ChainResult& chain) {
  std::vector<RegimeInterval> intervals;
  for (const SpeedResult& s : chain.speeds) {
    const ResponseClass& response = s.classification.response;
    if (!intervals.empty() && intervals.back().response == response) {
      intervals.back().to = s.Omega;
      continue;
    }
    intervals.push_back({s.Omega, s.Omega, response});
  }
  return intervals;
}

}  // namespace whirl
