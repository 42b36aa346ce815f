// A synthetic map for tests: onset = base + slope·value on every row, one direction, the second speed struck.
#pragma once

#include <string>
#include <vector>

#include "pipeline/map_result.hpp"
#include "study/map_study.hpp"

namespace whirl {

inline MapResult linear_map(const std::string& key, std::vector<double> values, double base, double slope) {
  MapResult map;
  map.spec.controller = "tvs";
  map.spec.param = parse_map_parameter(key);
  map.spec.directions = {Direction::up};
  map.spec.omegas = {0.5, 0.6};
  for (std::size_t i = 0; i < values.size(); ++i) {
    map.spec.rows.push_back({values[i], {}, {}, {}});
    MapChain c;
    c.index = i;
    c.value = values[i];
    c.speeds = {{0.5, {ResponseKind::periodic, 1}, 0.25}, {0.6, {ResponseKind::struck_stator, 0}, 1.0}};
    c.onset.found = true;
    c.onset.refined = base + slope * values[i];
    c.struck = {{0.6, 0.6}};
    map.chains.push_back(c);
  }
  return map;
}

}  // namespace whirl
