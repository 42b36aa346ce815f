// Analysis results as JSON (docs/interfaces.md): the `whirl orbit` object and the per-speed rows of a sweep.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "analysis/classify.hpp"
#include "analysis/onset.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/sweep.hpp"
#include "report/json_number.hpp"  // number_or_null

namespace whirl {

nlohmann::json peaks_json(const std::vector<Peak>& peaks);  // [{frequency, power_db, label}, …]

// The `whirl orbit --format json` object, for one speed with its time series and peaks.
nlohmann::json orbit_json(const std::string& controller, const SpeedResult& speed, const std::vector<Peak>& peaks);

// One speed of a sweep: class, period, section points, multipliers, exponent, contact metrics.
nlohmann::json speed_json(const SpeedResult& speed);

nlohmann::json onset_json(const Onset& onset);  // null when not found
nlohmann::json intervals_json(const std::vector<RegimeInterval>& intervals);

}  // namespace whirl
