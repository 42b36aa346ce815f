// whirl drop STUDY.toml --controller NAME --omega W [--format csv|json] [--set KEY=VALUE]...
#include <cmath>
#include <iostream>

#include "analysis/drop.hpp"
#include "cli/commands.hpp"
#include "cli/transient_output.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"

namespace whirl::cli {

int run_drop_command(const DropOptions& options) {
  const Study study = load_study(options.study, options.overrides);
  const ControllerSpec* controller = study.find_controller(options.controller);
  if (!controller) {
    std::cerr << options.study << ": --controller " << options.controller << " is not a controller of the study\n";
    return 2;
  }
  if (!(std::isfinite(options.omega) && options.omega >= 1e-3 && options.omega <= 1e3)) {
    std::cerr << "--omega must be in [0.001, 1000], the speed ratios a run can resolve (got " << options.omega << ")\n";
    return 2;
  }
  if (const auto problem = drop_gravity_problem(study.rotor.W)) {
    std::cerr << options.study << ": model.W must be " << *problem << " (got " << study.rotor.W
              << "); set [model] W or --set model.W=…\n";
    return 2;
  }
  const DropSpec spec = study.drop.value_or(DropSpec{});
  if (const auto problem = drop_coast_problem(options.omega, spec.deceleration, spec.duration)) {
    std::cerr << options.study << ": drop.deceleration must be " << *problem << " at --omega " << options.omega
              << " (got " << spec.deceleration << ")\n";
    return 2;
  }
  DropSettings settings;
  settings.sweep = sweep_settings(study, study.simulation.section_points);
  settings.Omega = options.omega;
  settings.tau_drop = spec.tau;
  settings.duration = spec.duration;
  settings.supply = spec.bias_on ? MagnetSupply::bias_only : MagnetSupply::off;
  settings.deceleration = spec.deceleration;
  settings.samples_per_period = spec.samples_per_period;
  settings.keep_history = options.format == "csv";
  const DropOutcome outcome = run_drop(study.rotor, controller->gains, settings);
  if (options.format == "csv") {
    write_history_header(std::cout, false);
    write_history(std::cout, outcome.history, -1.0);
    return 0;
  }
  std::cout << drop_json(controller->name, outcome).dump(2) << '\n';
  return 0;
}

}  // namespace whirl::cli
