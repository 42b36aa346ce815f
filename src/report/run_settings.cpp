#include "report/run_settings.hpp"

#include <stdexcept>

namespace whirl {

SweepSettings sweep_settings(const Study& study, int section_points) {
  SweepSettings settings;
  settings.simulation = study.simulation;
  settings.simulation.section_points = section_points;
  settings.start = study.restart == Restart::from_rest ? ChainStart::initial_state : ChainStart::continuation;
  return settings;
}

Direction parse_direction(const std::string& text) {
  if (text == "up") return Direction::up;
  if (text == "down") return Direction::down;
  throw std::invalid_argument("direction must be up or down (got " + text + ")");
}

std::vector<ChainSpec> chains_for(const ControllerSpec& controller, const std::vector<std::string>& directions,
                                  const std::vector<double>& omegas) {
  std::vector<ChainSpec> chains;
  for (const std::string& d : directions) chains.push_back({controller.name, controller.gains, parse_direction(d), omegas});
  return chains;
}

}  // namespace whirl
