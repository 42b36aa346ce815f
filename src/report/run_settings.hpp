// From a validated study to the analysis stage's inputs: the sweep settings and the continuation chains.
#pragma once

#include <string>
#include <vector>

#include "analysis/sweep.hpp"
#include "report/study.hpp"

namespace whirl {

// Settings for one speed or a sweep: the study's simulation, its restart rule, and `section_points`
// section points per speed.
SweepSettings sweep_settings(const Study& study, int section_points);

// One chain per requested direction for a controller, over `omegas` (ascending).
std::vector<ChainSpec> chains_for(const ControllerSpec& controller, const std::vector<std::string>& directions,
                                  const std::vector<double>& omegas);

Direction parse_direction(const std::string& text);  // "up" | "down"; throws std::invalid_argument

}  // namespace whirl
