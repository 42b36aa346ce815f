// A computed map as its outputs (docs/interfaces.md): the CSV rows `param,omega,direction,class,period,
// max_radius`, the JSON onset curves and the regime-map figure input.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/param_map.hpp"
#include "figure/map_figures.hpp"
#include "pipeline/map_result.hpp"

namespace whirl {

// Every speed of every chain, in chain order: the `whirl map --format csv` text (header included).
std::string map_csv(const MapResult& map);
// {"controller", "key", "values", "omegas", "directions", "onset": {DIR: [{value, onset}]},
//  "struck": {DIR: [{value, bands: [[from, to]]}]}, "slope": {DIR: {slope, rows}}}
nlohmann::json map_json(const MapResult& map);
// The regime map of the first direction, with every direction's onset curve.
RegimeMapInput regime_map_input(const MapResult& map, const ControllerLook& look);

// Markup label of a key's last part: P2 → "P_2", alpha → "α", mu → "μ".
std::string param_label(const MapParameter& param);

}  // namespace whirl
