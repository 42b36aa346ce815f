// whirl runup STUDY.toml --controller NAME --omega FROM:TO --rate R[,R…] [--format csv|json] [--set KEY=VALUE]...
#include <cmath>
#include <iostream>
#include <sstream>

#include "analysis/runup.hpp"
#include "cli/commands.hpp"
#include "cli/transient_output.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"

namespace whirl::cli {

namespace {

// FROM:TO, two finite speeds in [0.001, 1000] that differ.
bool parse_speeds(const std::string& text, double& from, double& to, std::string& error) {
  const auto colon = text.find(':');
  error = "--omega must be FROM:TO with two speed ratios in [0.001, 1000] (FROM > TO: a coast-down) (got " + text + ")";
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos) return false;
  try {
    std::size_t used = 0;
    from = std::stod(text.substr(0, colon), &used);
    if (used != colon) return false;
    const std::string rest = text.substr(colon + 1);
    to = std::stod(rest, &used);
    if (used != rest.size()) return false;
  } catch (const std::exception&) {
    return false;
  }
  if (!(from >= 1e-3 && from <= 1e3 && to >= 1e-3 && to <= 1e3)) return false;
  if (const auto problem = ramp_ends_problem(from, to)) {
    error = "--omega TO must be " + *problem + " (got " + text + ")";
    return false;
  }
  return true;
}

bool parse_rates(const std::string& text, std::vector<double>& rates) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const double r = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(r)) return false;
      rates.push_back(r);
    } catch (const std::exception&) {
      return false;
    }
  }
  return !rates.empty();
}

}  // namespace

int run_runup_command(const RunupOptions& options) {
  const Study study = load_study(options.study, options.overrides);
  const ControllerSpec* controller = study.find_controller(options.controller);
  if (!controller) {
    std::cerr << options.study << ": --controller " << options.controller << " is not a controller of the study\n";
    return 2;
  }
  double from = 0.0, to = 0.0;
  std::string error;
  if (!parse_speeds(options.omega, from, to, error)) {
    std::cerr << error << '\n';
    return 2;
  }
  std::vector<double> rates;
  if (!parse_rates(options.rate, rates)) {
    std::cerr << "--rate must be one rate |dΩ/dτ| or a comma-separated list of them (got " << options.rate << ")\n";
    return 2;
  }
  for (double rate : rates)
    if (const auto problem = ramp_rate_problem(from, to, rate, study.simulation.solver.step_budget)) {
      std::cerr << "--rate " << rate << " must be " << *problem << '\n';
      return 2;
    }
  RunupSettings settings;
  settings.sweep = sweep_settings(study, study.simulation.section_points);
  settings.samples_per_period = options.samples_per_period;
  settings.branch_speeds = options.branch_speeds;
  settings.keep_history = options.format == "csv";
  const std::vector<RampOutcome> outcomes = run_runup(study.rotor, controller->gains, from, to, rates, settings);
  if (options.format == "csv") {
    write_history_header(std::cout, true);
    for (const RampOutcome& o : outcomes) write_history(std::cout, o.history, o.rate);
    return 0;
  }
  nlohmann::json all = nlohmann::json::array();
  for (const RampOutcome& o : outcomes) all.push_back(ramp_json(controller->name, o));
  std::cout << nlohmann::json{{"controller", controller->name}, {"ramps", all}}.dump(2) << '\n';
  return 0;
}

}  // namespace whirl::cli
