// A computed map (docs/interfaces.md): every chain of a [[map]] or `whirl map`, with the Mathieu verdicts and
// natural frequencies its figure draws beside it.
#pragma once

#include <optional>
#include <vector>

#include "analysis/param_map.hpp"

namespace whirl {

struct MapResult {  // filled by the map stage (pipeline/map_stage.cpp; cli/map_command.cpp through it)
  MapSpec spec;
  std::vector<MapChain> chains;           // MapSpec order: row-major, directions inside
  std::vector<bool> mathieu_unstable;     // rows × omegas for a TVS controller, else empty
  std::vector<double> natural_frequency;  // per row for a stiffness key, else empty
  std::optional<double> study_value;      // the study's own value of the key, when it has one
};

}  // namespace whirl
