// whirl orbit STUDY.toml --controller NAME --omega W [--format json|csv] [--set KEY=VALUE]...
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "analysis/spectrum.hpp"
#include "analysis/sweep.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "output/machine.hpp"
#include "output/results_json.hpp"
#include "pipeline/work_estimate.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"
#include "study/study_schema.hpp"

namespace whirl::cli {

namespace {

// The spectral peaks of x over every recorded period, labelled as the report labels them.
std::vector<Peak> response_peaks(const Study& study, const ControllerSpec& controller, const SpeedResult& speed) {
  std::vector<double> x, y;
  const int per_period = study.simulation.samples_per_period;
  if (!last_periods(speed, per_period, static_cast<int>(speed.series.size()) / std::max(per_period, 1), x, y))
    return {};
  return find_peaks(power_spectrum(x, speed.Omega, static_cast<int>(x.size()) / per_period),
                    peak_options(study, controller, speed.classification.response));
}

}  // namespace

int run_orbit_command(const OrbitOptions& options) {
  const Study study = load_study(options.study, options.overrides);
  const ControllerSpec* controller = study.find_controller(options.controller);
  if (!controller) {
    std::cerr << options.study << ": --controller " << options.controller << " is not a controller of the study\n";
    return exit_status::bad_input;
  }
  if (option_problem("--omega", options.omega)) {
    std::cerr << "--omega must be in [0.001, 1000], the speed ratios a run can resolve (got " << options.omega << ")\n";
    return exit_status::bad_input;
  }
  refuse_unbounded(estimate_orbit(study, options.omega), study, 1);
  SweepSettings settings = sweep_settings(study, study.simulation.section_points);
  settings.keep_series = options.format == "csv" || study.simulation.samples_per_period > 0;
  const SpeedResult speed =
      analyse_speed(study.rotor, controller->gains, options.omega, study.simulation.initial_state, settings);
  const PhysicalUnits* units = study.units ? &*study.units : nullptr;
  if (options.format == "csv") {
    std::cout << (units ? "tau,x,y,vx,vy," + physical_series_header + "\n" : "tau,x,y,vx,vy\n");
    std::cout.precision(10);
    for (std::size_t i = 0; i < speed.series.size(); ++i) {
      const State& s = speed.series[i];
      std::cout << speed.series_tau[i] << ',' << s[0] << ',' << s[1] << ',' << s[2] << ',' << s[3];
      if (units) std::cout << physical_series_row(*units, controller->gains, options.omega, speed.series_tau[i], s);
      std::cout << '\n';
    }
    return 0;
  }
  nlohmann::json out = orbit_json(controller->name, speed, response_peaks(study, *controller, speed));
  if (units) {
    out["physical"] = physical_speed_json(*units, study.rotor, speed);
    out["physical"]["loads"] = loads_json(
        bearing_loads(study.rotor, controller->gains, speed.Omega, speed.series_tau, speed.series), study.rotor, units);
  }
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace whirl::cli
