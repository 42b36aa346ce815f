// From a map request (a [[map]] of the study, or `whirl map --param KEY=FROM:TO:COUNT`) to the map's chains:
// the key is checked to be a numeric key that changes the chains, of the map's own controller when it is a
// gain; every value is applied like `--set KEY=VALUE` and the study validated again, so a value out of range
// (P1 below 1 + α/2, a negative U) is refused with exit status 2 before any computation.
#pragma once

#include <string>

#include "analysis/param_map.hpp"
#include "study/study.hpp"

namespace whirl {

// A mappable key split into its target and field ("controller.tvs.P2" → controller, "P2"); the key must
// already be known to be mappable (build_map checks it against the schema first).
MapParameter parse_map_parameter(const std::string& key);

// The map's chains. Throws StudyError for a bad controller, key, range or value.
MapSpec build_map(const Study& study, const MapRequest& request);

// The natural frequency √(gain − 1 − α/2) of each row when the key is a stiffness gain (p, P1) or α, else
// empty (the contact-free natural frequency; NaN where the gain is below 1 + α/2).
std::vector<double> map_natural_frequency(const MapSpec& spec);

}  // namespace whirl
