#include "study/run_settings.hpp"
#include "study/study_schema.hpp"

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

std::vector<std::vector<CensusStart>> census_extra_starts(const Study& study, const ControllerSpec& controller,
                                                          const std::vector<double>& omegas) {
  std::vector<std::vector<CensusStart>> extra;
  for (double omega : omegas) {
    CensusStart rest;
    rest.state = study.simulation.initial_state;
    rest.origin = "initial-state";
    extra.push_back({rest, linear_orbit_start(study.rotor, controller.gains, omega, 1.0, "linear-orbit")});
  }
  return extra;
}

std::vector<double> GridRange::values() const {
  std::vector<double> out(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i)
    out[static_cast<std::size_t>(i)] = i == count - 1 ? to : from + (to - from) * i / (count - 1);
  return out;
}

std::optional<GridRange> parse_grid_range(const std::string& text, const std::string& option, int max_count,
                                          std::string& error) {
  const auto refuse = [&](const std::string& why) {
    error = option + " must be FROM:TO:COUNT" + why + " (got " + text + ")";
    return std::nullopt;
  };
  const std::size_t first = text.find(':'), second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos) return refuse("");
  const std::string parts[3] = {text.substr(0, first), text.substr(first + 1, second - first - 1),
                                text.substr(second + 1)};
  GridRange range;
  try {
    std::size_t used_from = 0, used_to = 0, used_count = 0;
    range.from = std::stod(parts[0], &used_from);
    range.to = std::stod(parts[1], &used_to);
    const long long n = std::stoll(parts[2], &used_count);
    range.count = static_cast<int>(std::clamp<long long>(n, -1, 1LL << 30));
    if (used_from != parts[0].size() || used_to != parts[1].size() || used_count != parts[2].size())
      return refuse(" with numbers");
  } catch (const std::exception&) {  // std::stod / std::stoll: no number, or out of range
    return refuse(" with numbers");
  }
  if (!std::isfinite(range.from) || !std::isfinite(range.to) || !(range.to > range.from))
    return refuse(" with FROM < TO, finite");
  if (range.count < 2 || range.count > max_count)
    return refuse(" with COUNT in [2, " + std::to_string(max_count) + "]");
  return range;
}

std::optional<GridRange> parse_omega_range(const std::string& text, std::string& error) {
  const std::optional<GridRange> omega = parse_grid_range(text, "--omega", 100000, error);
  if (const auto& r = option_key("--omega").range; omega && !(r.contains(omega->from) && r.contains(omega->to))) {
    error = "--omega needs 0.001 ≤ FROM < TO ≤ 1000, the speed ratios a run can resolve (got " + text + ")";
    return std::nullopt;
  }
  return omega;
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
