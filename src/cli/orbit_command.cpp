// whirl orbit STUDY.toml --controller NAME --omega W [--format json|csv] [--set KEY=VALUE]...
#include <cmath>
#include <iostream>

#include "analysis/spectrum.hpp"
#include "analysis/sweep.hpp"
#include "cli/commands.hpp"
#include "report/results_json.hpp"
#include "report/run_settings.hpp"
#include "report/study.hpp"

namespace whirl::cli {

namespace {

std::vector<Peak> response_peaks(const Study& study, const ControllerSpec& controller, const SpeedResult& speed) {
  if (speed.series.empty() || study.simulation.samples_per_period <= 0) return {};
  std::vector<double> x;
  x.reserve(speed.series.size());
  for (const State& s : speed.series) x.push_back(s[0]);
  const int periods = static_cast<int>(speed.series.size()) / study.simulation.samples_per_period;
  x.resize(static_cast<std::size_t>(periods) * study.simulation.samples_per_period);
  const Spectrum spectrum = power_spectrum(x, speed.Omega, periods);
  PeakOptions options;
  options.natural_frequency = std::sqrt(linear_stiffness(study.rotor, controller.gains.mean_gain()));
  return find_peaks(spectrum, options);
}

}  // namespace

int run_orbit_command(const OrbitOptions& options) {
  const Study study = load_study(options.study, options.overrides);
  const ControllerSpec* controller = study.find_controller(options.controller);
  if (!controller) {
    std::cerr << options.study << ": --controller " << options.controller << " is not a controller of the study\n";
    return 2;
  }
  if (!(std::isfinite(options.omega) && options.omega > 0.0)) {
    std::cerr << "--omega must be a finite speed ratio > 0 (got " << options.omega << ")\n";
    return 2;
  }
  SweepSettings settings = sweep_settings(study, study.simulation.section_points);
  settings.keep_series = options.format == "csv" || study.simulation.samples_per_period > 0;
  const SpeedResult speed = analyse_speed(study.rotor, controller->gains, options.omega,
                                          study.simulation.initial_state, settings);
  if (options.format == "csv") {
    std::cout << "tau,x,y,vx,vy\n";
    std::cout.precision(10);
    for (std::size_t i = 0; i < speed.series.size(); ++i) {
      const State& s = speed.series[i];
      std::cout << speed.series_tau[i] << ',' << s[0] << ',' << s[1] << ',' << s[2] << ',' << s[3] << '\n';
    }
    return 0;
  }
  std::cout << orbit_json(controller->name, speed, response_peaks(study, *controller, speed)).dump(2) << '\n';
  return 0;
}

}  // namespace whirl::cli
