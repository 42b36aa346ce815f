// An attractor census as its outputs (docs/interfaces.md): the CSV rows `omega,attractor,class,period,
// basin_fraction,basin_low,basin_high,max_radius,contact_fraction,starts`, one per attractor per speed, and the
// JSON that adds the refined orbits, the start → attractor table, each speed's envelope verdict and the
// branches across Ω.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/attractor_census.hpp"
#include "analysis/attractor_continuation.hpp"

namespace whirl {

struct CensusResult {  // filled by the census stage (cli/attractors_command.cpp, report/runs.cpp)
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

std::string census_csv(const CensusResult& census);
nlohmann::json census_json(const CensusResult& census);

}  // namespace whirl
