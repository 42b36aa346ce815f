// From a validated study to the analysis stage's inputs: the sweep settings and the continuation chains.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/spectrum.hpp"
#include "analysis/stability.hpp"
#include "analysis/sweep.hpp"
#include "study/study.hpp"

namespace whirl {

// Settings for one speed or a sweep: the study's simulation, its restart rule, and `section_points`
// section points per speed.
SweepSettings sweep_settings(const Study& study, int section_points);

// Section points at a detail speed: the study's section_points, or more when the spectrum needs more periods.
int detail_section_points(const Study& study);

// Forcing periods of each cascade spectrum.
inline constexpr int cascade_periods = 64;

// The stability pass: the study's solver and section phase, multiplier crossings bisected to onset_tol.
StabilitySettings stability_settings(const Study& study);

// One chain per requested direction for a controller, over `omegas` (ascending).
std::vector<ChainSpec> chains_for(const ControllerSpec& controller, const std::vector<Direction>& directions,
                                  const std::vector<double>& omegas);

std::optional<Direction> direction_named(std::string_view name);  // "up" | "down"; nullopt for anything else
std::vector<std::string> direction_names(const std::vector<Direction>& directions);  // {"up", "down"}
// The directions a --direction option asks for: "up", "down", "both" (up then down), or, empty, the study's
// own; nullopt for anything else (the caller names the option in its error).
std::optional<std::vector<Direction>> requested_directions(std::string_view option,
                                                           const std::vector<Direction>& study_directions);

struct GridRange {  // FROM:TO:COUNT, count values evenly spaced with exact ends
  double from = 0.0, to = 0.0;
  int count = 0;
  std::vector<double> values() const;
};
// "FROM:TO:COUNT" with finite FROM < TO and COUNT in [2, max_count]: the one parser of whirl sweep's and whirl
// map's --omega, --param and a [[map]]'s ranges. nullopt when it is not, with `error` naming `option` and the text.
std::optional<GridRange> parse_grid_range(const std::string& text, const std::string& option, int max_count,
                                          std::string& error);
// An --omega range: a grid range of at most 100000 speeds within [0.001, 1000], the speed ratios a run resolves.
std::optional<GridRange> parse_omega_range(const std::string& text, std::string& error);

// The extra starts of a census at each speed: the study's initial state ("initial-state") and the linear
// synchronous orbit ("linear-orbit"). They are reported but not counted in basin fractions.
std::vector<std::vector<CensusStart>> census_extra_starts(const Study& study, const ControllerSpec& controller,
                                                          const std::vector<double>& omegas);

// x and y of the last `periods` whole forcing periods of a speed's time series (`per_period` samples each);
// false when fewer than 2 periods were recorded (the rotor struck the stator, or no series was kept).
bool last_periods(const SpeedResult& speed, int per_period, int periods, std::vector<double>& x,
                  std::vector<double>& y);

// Peak labelling for a controller's response: rational multiples n·Ω/m only where the response can have them
// (m ≤ its period for a confirmed period-n orbit; m = 1, the harmonics, otherwise — a quasi-periodic line
// near 19Ω/13 is not a subharmonic), and the contact-free natural frequency √(Kp − 1 − α/2).
PeakOptions peak_options(const Study& study, const ControllerSpec& controller, const ResponseClass& response);

}  // namespace whirl
