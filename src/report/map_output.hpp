// A computed map as its outputs (docs/interfaces.md): the CSV rows `param,omega,direction,class,period,
// max_radius`, the JSON onset curves, the regime-map figure input, and the sentence that says, computed from
// two maps, whether the onset follows the mean gain, the modulation, or both.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/param_map.hpp"
#include "figure/map_figures.hpp"

namespace whirl {

struct MapResult {  // filled by the map stage (cli/map_command.cpp, report/runs.cpp)
  MapSpec spec;
  std::vector<MapChain> chains;           // MapSpec order: row-major, directions inside
  std::vector<bool> mathieu_unstable;     // rows × omegas for a TVS controller, else empty
  std::vector<double> natural_frequency;  // per row for a stiffness key, else empty
  std::optional<double> study_value;      // the study's own value of the key, when it has one
};

// Every speed of every chain, in chain order: the `whirl map --format csv` text (header included).
std::string map_csv(const MapResult& map);
// {"controller", "key", "values", "omegas", "directions", "onset": {DIR: [{value, onset}]},
//  "struck": {DIR: [{value, bands: [[from, to]]}]}, "slope": {DIR: {slope, rows}}}
nlohmann::json map_json(const MapResult& map);
// The regime map of the first direction, with every direction's onset curve.
RegimeMapInput regime_map_input(const MapResult& map, const ControllerLook& look);

// Markup label of a key's last part: P2 → "P_2", alpha → "α", mu → "μ".
std::string param_label(const std::string& key);

// What the onset follows: the mean gain (at least 80 % of the combined shift), the modulation (at most 20 %),
// or both.
enum class OnsetDriver { mean_gain, modulation, both };
const char* to_string(OnsetDriver driver);  // "mean gain", "modulation", "both"
// In a sentence, after "the onset follows": "the mean gain", "the modulation", "both the mean gain and the
// modulation".
std::string follows_text(OnsetDriver driver);

// What moves the onset, from a map over the mean gain (p or P1) and one over the modulation P2 of the same
// controller family: the onset shift each buys over the step from PD's p to the TVS gains (mean_step =
// P1 − p, modulation_step = P2). Both shifts are slopes × steps from the maps' least-squares fits, and only
// inside the values a fit used: the onset is not linear in the gain (it follows √(gain − 1 − α/2)), so a
// step that leaves the map is not extrapolated. Then `steps_inside` is false, the shifts, share and verdict
// are not stated (NaN shifts), and the sentence gives the slopes with their ranges only.
struct OnsetAttribution {
  std::string mean_key;                             // the mean-gain map's key: "controller.tvs.P1" (or PD's p)
  double mean_slope = 0.0, modulation_slope = 0.0;  // dΩ_onset/dP1, dΩ_onset/dP2
  double mean_from = 0.0, mean_to = 0.0;            // the mean-gain step on the map's axis: PD's p → TVS's P1
  double mean_step = 0.0, modulation_step = 0.0;    // P1 − p, P2
  bool steps_inside = true;                         // both steps lie inside the values their fits used
  double mean_shift = 0.0, modulation_shift = 0.0;  // slope × step (NaN when !steps_inside)
  double mean_share = 0.0;                          // |mean shift| / (|mean shift| + |modulation shift|)
  OnsetSlope mean_fit, modulation_fit;              // rows and value ranges the slopes come from
  OnsetDriver verdict = OnsetDriver::both;          // meaningful only when steps_inside
  std::string sentence;                             // for the report
  std::string slopes_sentence;  // the slopes over their ranges only: where a direct comparison measures the steps
};
// A share below 20 % of the total shift counts as not moving the onset. nullopt when a slope is missing.
// The mean-gain step runs from mean_from to mean_to on the mean map's axis; the modulation step from 0.
std::optional<OnsetAttribution> attribute_onset(const MapResult& mean_map, const MapResult& modulation_map,
                                                double mean_from, double mean_to, double modulation_step);

}  // namespace whirl
