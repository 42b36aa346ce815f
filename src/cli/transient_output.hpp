// What `whirl runup` and `whirl drop` print: the outcome objects (JSON) and the decimated time history (CSV
// `tau,omega,x,y,vx,vy,r,contact_force`, a run-up's rows with its rate appended).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/drop.hpp"
#include "analysis/runup.hpp"
#include "model/units.hpp"

namespace whirl::cli {

// With `units`, the rate in rpm/s and the strike speed in rpm too (rate_rpm_per_s, strike_rpm).
nlohmann::json ramp_json(const std::string& controller, const RampOutcome& outcome,
                         const PhysicalUnits* units = nullptr);
nlohmann::json drop_json(const std::string& controller, const DropOutcome& outcome);

// The header and rows; `rate` (when ≥ 0) is appended to every row as the column `rate`.
void write_history_header(std::ostream& out, bool with_rate);
void write_history(std::ostream& out, const std::vector<HistorySample>& history, double rate);

}  // namespace whirl::cli
