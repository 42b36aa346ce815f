#include "pipeline/census_result.hpp"

#include <utility>

namespace whirl {

CensusResult finish_census(std::string controller, const CensusSettings& settings, const SafetyLimits& limits,
                           std::vector<SpeedCensus> speeds) {
  CensusResult result;
  result.controller = std::move(controller);
  result.settings = settings;
  result.limits = limits;
  result.speeds = std::move(speeds);
  result.branches = continue_attractors(result.speeds, settings);
  result.bands = envelope_bands(result.speeds, limits);
  return result;
}

}  // namespace whirl
