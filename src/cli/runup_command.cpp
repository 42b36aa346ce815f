// whirl runup STUDY.toml --controller NAME --omega FROM:TO --rate R[,R…] [--format csv|json] [--out DIR]
//             [--samples-per-period N] [--branch-speeds N] [--set KEY=VALUE]...
#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/runup.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/transient_output.hpp"
#include "figure/naming.hpp"
#include "figure/transient_figures.hpp"
#include "output/publish.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"
#include "study/study_schema.hpp"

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
  if (option_problem("--omega", from) || option_problem("--omega", to)) return false;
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

std::size_t controller_index(const Study& study, const std::string& name) {
  for (std::size_t i = 0; i < study.controllers.size(); ++i)
    if (study.controllers[i].name == name) return i;
  return 0;
}

// The steady largest radius per speed in both directions over [lo, hi], for the radius figure.
std::vector<SteadyRadius> steady_radii(const Study& study, const ControllerSpec& controller, double lo, double hi,
                                       int count, const SweepSettings& settings) {
  std::vector<double> omegas;
  for (int i = 0; i < count; ++i) omegas.push_back(i == count - 1 ? hi : lo + (hi - lo) * i / (count - 1));
  std::vector<SteadyRadius> out;
  for (const ChainResult& chain :
       run_sweeps(study.rotor, chains_for(controller, {Direction::up, Direction::down}, omegas), settings, 1)) {
    SteadyRadius s;
    s.direction = to_string(chain.spec.direction);
    for (const SpeedResult& speed : chain.speeds) {
      s.omega.push_back(speed.Omega);
      s.radius.push_back(speed.classification.response.kind == ResponseKind::struck_stator ? std::nan("")
                                                                                           : speed.max_radius);
    }
    out.push_back(std::move(s));
  }
  return out;
}

void write_runup_files(const std::filesystem::path& dir, const Study& study, const ControllerSpec& controller,
                       const std::vector<RampOutcome>& outcomes, const std::vector<SteadyRadius>& steady,
                       const std::vector<int>& rows_per_period, const std::string& json) {
  const ControllerLook look = controller_look(controller_index(study, controller.name), controller.label);
  RenderOptions render;
  render.dpi = study.figures.dpi;
  const auto save = [&](const Figure& figure, const std::string& stem) {
    for (const std::string& format : study.figures.formats) save_figure(figure, dir / (stem + "." + format), render);
  };
  RunupRadiusInput radius;
  radius.controller = look;
  radius.clearance = study.rotor.clearance;
  radius.steady = steady;
  for (const RampOutcome& o : outcomes)
    radius.ramps.push_back({o.rate, o.envelope_Omega, o.envelope_radius, o.strike_Omega});
  save(runup_radius_figure(radius, study.figures.preset), controller.name + "-runup-radius");
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    SpectrogramInput spectrogram;
    spectrogram.controller = look;
    spectrogram.rate = outcomes[i].rate;
    spectrogram.columns = spectrogram_columns(ramp_spectrogram(outcomes[i], rows_per_period[i], SpectrogramSettings{}));
    save(runup_spectrogram_figure(spectrogram, study.figures.preset),
         controller.name + "-runup-spectrogram-" + std::to_string(i + 1));
  }
  std::ostringstream csv;
  write_history_header(csv, true);
  for (const RampOutcome& o : outcomes) write_history(csv, o.history, o.rate);
  write_output_file(dir / (controller.name + "-runup.csv"), csv.str());
  write_output_file(dir / (controller.name + "-runup.json"), json);
}

}  // namespace

int run_runup_command(const RunupOptions& options) {
  const Study study = load_study(options.study, options.overrides);
  const ControllerSpec* controller = study.find_controller(options.controller);
  if (!controller) {
    std::cerr << options.study << ": --controller " << options.controller << " is not a controller of the study\n";
    return exit_status::bad_input;
  }
  // The ramps: --omega and --rate, or without both the study's [[runup]] tables of this controller.
  std::vector<RunupSpec> plans;
  if (options.omega.empty() && options.rate.empty()) {
    for (const RunupSpec& spec : study.runups)
      if (spec.controller == controller->name) plans.push_back(spec);
    if (plans.empty()) {
      std::cerr << options.study << ": --omega and --rate are required: the study has no [[runup]] for controller "
                << controller->name << '\n';
      return exit_status::bad_input;
    }
  } else {
    RunupSpec spec;
    spec.controller = controller->name;
    std::string error;
    if (!parse_speeds(options.omega, spec.from, spec.to, error)) {
      std::cerr << error << '\n';
      return exit_status::bad_input;
    }
    if (!parse_rates(options.rate, spec.rates)) {
      std::cerr << "--rate must be one rate |dΩ/dτ| or a comma-separated list of them (got " << options.rate << ")\n";
      return exit_status::bad_input;
    }
    for (double rate : spec.rates)
      if (const auto problem = ramp_rate_problem(spec.from, spec.to, rate, study.simulation.solver.step_budget)) {
        std::cerr << "--rate " << rate << " must be " << *problem << '\n';
        return exit_status::bad_input;
      }
    spec.samples_per_period = options.samples_per_period;
    spec.branch_speeds = options.branch_speeds;
    plans.push_back(spec);
  }
  OutputFolder folder("runup", options.out, {study_folder(study.path)}, "--out " + options.out,
                      options.force);  // refused before any computation when not whirl's to replace
  std::vector<RampOutcome> outcomes;
  std::vector<int> rows_per_period;
  RunupSettings settings;
  settings.sweep = sweep_settings(study, study.simulation.section_points);
  settings.keep_history = options.format == "csv" || folder.wanted();
  double lo = plans.front().from, hi = lo;
  int branch_speeds = 0;
  for (const RunupSpec& plan : plans) {
    settings.samples_per_period = plan.samples_per_period;
    settings.branch_speeds = plan.branch_speeds;
    for (RampOutcome& o : run_runup(study.rotor, controller->gains, plan.from, plan.to, plan.rates, settings)) {
      outcomes.push_back(std::move(o));
      rows_per_period.push_back(plan.samples_per_period);
    }
    lo = std::min({lo, plan.from, plan.to});
    hi = std::max({hi, plan.from, plan.to});
    branch_speeds = std::max(branch_speeds, plan.branch_speeds);
  }
  nlohmann::json all = nlohmann::json::array();
  for (const RampOutcome& o : outcomes)
    all.push_back(ramp_json(controller->name, o, study.units ? &*study.units : nullptr));
  const std::string json = nlohmann::json{{"controller", controller->name}, {"ramps", all}}.dump(2) + "\n";
  if (folder.wanted()) {
    const std::vector<SteadyRadius> steady =
        steady_radii(study, *controller, lo, hi, branch_speeds >= 2 ? branch_speeds : 40, settings.sweep);
    write_runup_files(folder.staging(), study, *controller, outcomes, steady, rows_per_period, json);
    folder.publish(study.name);
  }
  if (options.format == "csv") {
    write_history_header(std::cout, true);
    for (const RampOutcome& o : outcomes) write_history(std::cout, o.history, o.rate);
    return 0;
  }
  std::cout << json;
  return 0;
}

}  // namespace whirl::cli
