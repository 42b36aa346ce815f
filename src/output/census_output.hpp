// An attractor census as its outputs (docs/interfaces.md): the CSV rows `omega,attractor,class,period,
// basin_fraction,basin_low,basin_high,max_radius,contact_fraction,starts`, one per attractor per speed, and the
// JSON that adds the refined orbits, the start → attractor table, each speed's envelope verdict and the
// branches across Ω.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "pipeline/census_result.hpp"

namespace whirl {

std::string census_csv(const CensusResult& census);
nlohmann::json census_json(const CensusResult& census);

}  // namespace whirl
