// What moves the onset — the mean gain, the modulation, or both — computed from two maps of one controller
// family, and the sentence that says so.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pipeline/map_result.hpp"
#include "study/study.hpp"

namespace whirl {

// What the onset follows, from the mean gain's share of the combined shift |mean| / (|mean| + |modulation|)
// (docs/maps.md): the mean gain from mean_gain_driver_share on, the modulation up to modulation_driver_share,
// both ends inclusive; both in between.
enum class OnsetDriver { mean_gain, modulation, both };
inline constexpr double mean_gain_driver_share = 0.8;
inline constexpr double modulation_driver_share = 0.2;
OnsetDriver onset_driver(double mean_share);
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
  MapParameter mean_param;                          // the mean-gain map's key: controller.tvs.P1 (or PD's p)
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

// Which maps answer "mean gain, modulation, or both", and the answer: a TVS controller's P1 map (else a PD
// controller's p map) against its P2 map, stepped from the study's PD gain to the TVS gains.
struct MapAttribution {
  std::size_t mean_map = 0, modulation_map = 0;  // indices into the maps
  OnsetAttribution result;
};
std::optional<MapAttribution> attribute_from_maps(const Study& study, const std::vector<MapResult>& maps);

}  // namespace whirl
