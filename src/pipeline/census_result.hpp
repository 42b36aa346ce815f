// An attractor census over the speeds of one controller (docs/interfaces.md), finished: the attractors per
// speed, their branches across Ω and the envelope bands.
#pragma once

#include <string>
#include <vector>

#include "analysis/attractor_census.hpp"
#include "analysis/attractor_continuation.hpp"

namespace whirl {

struct CensusResult {  // filled by the census stage (cli/attractors_command.cpp, pipeline/census_stage.cpp)
  std::string controller;
  CensusSettings settings;
  SafetyLimits limits;
  std::vector<SpeedCensus> speeds;        // ascending Ω
  std::vector<AttractorBranch> branches;  // continue_attractors(speeds)
  std::vector<EnvelopeBand> bands;        // envelope_bands(speeds)
};

// The census over `speeds` finished: its branches and envelope bands.
CensusResult finish_census(std::string controller, const CensusSettings& settings, const SafetyLimits& limits,
                           std::vector<SpeedCensus> speeds);

}  // namespace whirl
