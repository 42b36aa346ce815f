#include "analysis/attractor_continuation.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

#include "analysis/census_core.hpp"

namespace whirl {

namespace {

State cloud_mean(const CensusAttractor& a) {
  State mean = State::Zero();
  for (const State& p : a.cloud) mean += p;
  return a.cloud.empty() ? mean : State(mean / static_cast<double>(a.cloud.size()));
}

// How far attractor b (next speed) is from a as its continuation; infinity when it cannot be.
double branch_distance(const CensusAttractor& a, const CensusAttractor& b, const CensusSettings& settings) {
  constexpr double never = std::numeric_limits<double>::infinity();
  if (a.absorbing() || b.absorbing()) return a.response.kind == b.response.kind ? 0.0 : never;
  if (a.response.kind == ResponseKind::periodic || b.response.kind == ResponseKind::periodic) {
    if (!(a.response == b.response)) return never;
    const double d = census_detail::cyclic_distance(a.orbit, b.orbit);
    return d <= settings.branch_tol ? d : never;
  }
  if (a.cloud.empty() || b.cloud.empty()) return never;
  const double d = (cloud_mean(a) - cloud_mean(b)).cwiseAbs().maxCoeff();
  return d <= 2.0 * settings.branch_tol ? d : never;
}

}  // namespace

std::vector<AttractorBranch> continue_attractors(const std::vector<SpeedCensus>& censuses,
                                                 const CensusSettings& settings) {
  std::vector<AttractorBranch> branches;
  std::vector<int> previous;  // branch of each attractor at the previous speed
  for (std::size_t s = 0; s < censuses.size(); ++s) {
    const SpeedCensus& here = censuses[s];
    std::vector<int> current(here.attractors.size(), -1);
    if (s > 0) {
      const SpeedCensus& before = censuses[s - 1];
      std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
      for (std::size_t a = 0; a < before.attractors.size(); ++a)
        for (std::size_t b = 0; b < here.attractors.size(); ++b) {
          const double d = branch_distance(before.attractors[a], here.attractors[b], settings);
          if (d < std::numeric_limits<double>::infinity()) pairs.emplace_back(d, a, b);
        }
      std::sort(pairs.begin(), pairs.end());
      std::vector<bool> taken(before.attractors.size(), false);
      for (const auto& [d, a, b] : pairs)
        if (!taken[a] && current[b] < 0) {
          taken[a] = true;
          current[b] = previous[a];
        }
    }
    for (std::size_t b = 0; b < here.attractors.size(); ++b) {
      const CensusAttractor& attractor = here.attractors[b];
      if (current[b] < 0) {
        AttractorBranch branch;
        branch.id = static_cast<int>(branches.size());
        branch.response = attractor.response;
        branch.absorbing = attractor.absorbing();
        branch.born = here.Omega;
        current[b] = branch.id;
        branches.push_back(std::move(branch));
      }
      AttractorBranch& branch = branches[current[b]];
      branch.points.push_back({static_cast<int>(s), static_cast<int>(b), attractor.basin});
      branch.died = here.Omega;
    }
    previous = std::move(current);
  }
  return branches;
}

std::vector<EnvelopeBand> envelope_bands(const std::vector<SpeedCensus>& censuses, const SafetyLimits& limits) {
  std::vector<EnvelopeBand> bands;
  for (const SpeedCensus& c : censuses) {
    const EnvelopeVerdict verdict = envelope_verdict(c, limits);
    const BasinInterval unsafe = unsafe_fraction(c, limits);
    if (bands.empty() || bands.back().verdict != verdict) {
      EnvelopeBand band;
      band.from = c.Omega;
      band.verdict = verdict;
      band.worst_unsafe = unsafe;
      band.worst_unsafe_omega = c.Omega;
      bands.push_back(band);
    }
    EnvelopeBand& band = bands.back();
    band.to = c.Omega;
    ++band.speeds;
    if (unsafe.fraction > band.worst_unsafe.fraction) {
      band.worst_unsafe = unsafe;
      band.worst_unsafe_omega = c.Omega;
    }
  }
  return bands;
}

}  // namespace whirl
