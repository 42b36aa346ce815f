#include "study/run_settings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace whirl {

SweepSettings sweep_settings(const Study& study, int section_points) {
  SweepSettings settings;
  settings.simulation = study.simulation;
  settings.simulation.section_points = section_points;
  settings.start = study.restart;
  return settings;
}

int detail_section_points(const Study& study) {
  return std::max(study.simulation.section_points, study.detail.spectrum_periods);
}

StabilitySettings stability_settings(const Study& study) {
  StabilitySettings settings;
  settings.continuation.section_phase = study.simulation.section_phase;
  settings.continuation.solver = study.simulation.solver;
  settings.crossing.tol = study.sweep.onset_tol;
  return settings;
}

std::optional<Direction> direction_named(std::string_view name) {
  if (name == "up") return Direction::up;
  if (name == "down") return Direction::down;
  return std::nullopt;
}

std::vector<std::string> direction_names(const std::vector<Direction>& directions) {
  std::vector<std::string> names;
  for (Direction d : directions) names.push_back(to_string(d));
  return names;
}

std::optional<std::vector<Direction>> requested_directions(std::string_view option,
                                                           const std::vector<Direction>& study_directions) {
  if (option.empty()) return study_directions;
  if (option == "both") return std::vector<Direction>{Direction::up, Direction::down};
  if (const std::optional<Direction> d = direction_named(option)) return std::vector<Direction>{*d};
  return std::nullopt;
}

std::vector<ChainSpec> chains_for(const ControllerSpec& controller, const std::vector<Direction>& directions,
                                  const std::vector<double>& omegas) {
  std::vector<ChainSpec> chains;
  for (Direction d : directions) chains.push_back({controller.name, controller.gains, d, omegas});
  return chains;
}

// x (and y) of the last `periods` whole periods of a time series sampled `per_period` times a period.
bool last_periods(const SpeedResult& speed, int per_period, int periods, std::vector<double>& x,
                  std::vector<double>& y) {
  if (per_period <= 0) return false;
  const int available = static_cast<int>(speed.series.size()) / per_period;
  periods = std::min(periods, available);
  if (periods < 2) return false;
  const std::size_t first = speed.series.size() - static_cast<std::size_t>(periods) * per_period;
  x.clear();
  y.clear();
  for (std::size_t i = first; i < speed.series.size(); ++i) {
    x.push_back(speed.series[i][0]);
    y.push_back(speed.series[i][1]);
  }
  return true;
}

PeakOptions peak_options(const Study& study, const ControllerSpec& c, const ResponseClass& response) {
  PeakOptions options;
  options.max_denominator = response.kind == ResponseKind::periodic ? std::max(1, response.period) : 1;
  const double k = linear_stiffness(study.rotor, c.gains.mean_gain());
  if (k > 0.0) options.natural_frequency = std::sqrt(k);
  return options;
}

}  // namespace whirl
