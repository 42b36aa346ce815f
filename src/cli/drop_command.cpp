// whirl drop STUDY.toml --controller NAME --omega W [--format csv|json] [--out DIR] [--set KEY=VALUE]...
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "analysis/drop.hpp"
#include "cli/commands.hpp"
#include "cli/transient_output.hpp"
#include "figure/naming.hpp"
#include "figure/transient_figures.hpp"
#include "output/publish.hpp"
#include "pipeline/transient_stage.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"

#include <sstream>
#include "cli/exit_status.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"
#include "study/study_schema.hpp"

namespace whirl::cli {

namespace {

void write_drop_files(const std::filesystem::path& dir, const Study& study, const ControllerSpec& controller,
                      const DropOutcome& o, const std::string& json) {
  std::size_t index = 0;
  for (std::size_t i = 0; i < study.controllers.size(); ++i)
    if (study.controllers[i].name == controller.name) index = i;
  DropInput in;
  in.controller = controller_look(index, controller.label);
  in.omega = o.Omega;
  in.clearance = study.rotor.clearance;
  in.tau_drop = o.tau_drop;
  in.settled = o.settled_state;
  in.whirl_frequency = o.whirl_frequency;
  for (const HistorySample& h : o.history) {
    in.tau.push_back(h.tau);
    in.x.push_back(h.s[0]);
    in.y.push_back(h.s[1]);
    in.contact_force.push_back(h.contact_force);
  }
  RenderOptions render;
  render.dpi = study.figures.dpi;
  for (const std::string& format : study.figures.formats) {
    save_figure(drop_orbit_figure(in, study.figures.preset), dir / (controller.name + "-drop-orbit." + format), render);
    save_figure(drop_time_figure(in, study.figures.preset), dir / (controller.name + "-drop-time." + format), render);
  }
  std::ostringstream csv;
  write_history_header(csv, false);
  write_history(csv, o.history, -1.0);
  write_output_file(dir / (controller.name + "-drop.csv"), csv.str());
  write_output_file(dir / (controller.name + "-drop.json"), json);
}

}  // namespace

int run_drop_command(const DropOptions& options) {
  const Study study = load_study(options.study, options.overrides);
  const ControllerSpec* controller = study.find_controller(options.controller);
  if (!controller) {
    std::cerr << options.study << ": --controller " << options.controller << " is not a controller of the study\n";
    return exit_status::bad_input;
  }
  const DropSpec spec = study.drop.value_or(DropSpec{});
  const double omega = options.omega.value_or(spec.omega);
  if (option_problem("--omega", omega)) {
    std::cerr << "--omega must be in [0.001, 1000], the speed ratios a run can resolve (got " << omega << ")\n";
    return exit_status::bad_input;
  }
  const RotorParams rotor = drop_rotor(study, spec);  // under drop.W when the study sets it
  if (const auto problem = drop_gravity_problem(rotor.W)) {
    std::cerr << options.study << ": model.W must be " << *problem << " (got " << study.rotor.W
              << "); set [model] W, drop.W or --set model.W=…\n";
    return exit_status::bad_input;
  }
  if (const auto problem = drop_coast_problem(omega, spec.deceleration, spec.duration)) {
    std::cerr << options.study << ": drop.deceleration must be " << *problem << " at --omega " << omega << " (got "
              << spec.deceleration << ")\n";
    return exit_status::bad_input;
  }
  OutputFolder folder("drop", options.out, {study_folder(study.path)}, "--out " + options.out,
                      options.force);  // refused before any computation when not whirl's to replace
  DropSettings settings;
  settings.sweep = sweep_settings(study, study.simulation.section_points);
  settings.Omega = omega;
  settings.tau_drop = spec.tau;
  settings.duration = spec.duration;
  settings.supply = spec.bias_on ? MagnetSupply::bias_only : MagnetSupply::off;
  settings.deceleration = spec.deceleration;
  settings.samples_per_period = spec.samples_per_period;
  settings.keep_history = options.format == "csv" || folder.wanted();
  const DropOutcome outcome = run_drop(rotor, controller->gains, settings);
  const std::string json = drop_json(controller->name, outcome).dump(2) + "\n";
  if (folder.wanted()) {
    write_drop_files(folder.staging(), study, *controller, outcome, json);
    folder.publish(study.name);
  }
  if (options.format == "csv") {
    write_history_header(std::cout, false);
    write_history(std::cout, outcome.history, -1.0);
    return 0;
  }
  std::cout << json;
  return 0;
}

}  // namespace whirl::cli
