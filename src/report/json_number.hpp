// A number that may be NaN (not computed) as JSON: null then. The one rule every JSON whirl writes follows,
// from the narrative's numbers (a finding's `numbers`) to the output formats.
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace whirl {

inline nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

}  // namespace whirl
