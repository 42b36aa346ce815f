// whirl sweep STUDY.toml --controller NAME [--omega FROM:TO:COUNT] [--direction up|down|both]
//             [--format csv|json] [--jobs N] [--set KEY=VALUE]...
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "analysis/onset.hpp"
#include "analysis/sweep.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "output/machine.hpp"
#include "output/report_csv.hpp"
#include "output/results_json.hpp"
#include "pipeline/work_estimate.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"

namespace whirl::cli {

int run_sweep_command(const SweepOptions& options) {
  const Study study = load_study(options.study, options.overrides);
  const ControllerSpec* controller = study.find_controller(options.controller);
  if (!controller) {
    std::cerr << options.study << ": --controller " << options.controller << " is not a controller of the study\n";
    return exit_status::bad_input;
  }
  SweepSpec sweep = study.sweep;
  if (!options.omega.empty()) {
    std::string error;
    const std::optional<GridRange> omega = parse_omega_range(options.omega, error);
    if (!omega) {
      std::cerr << error << '\n';
      return exit_status::bad_input;
    }
    sweep.from = omega->from, sweep.to = omega->to, sweep.count = omega->count;
  }
  const std::optional<std::vector<Direction>> requested = requested_directions(options.direction, sweep.directions);
  if (!requested) {
    std::cerr << "--direction must be up, down or both (got " << options.direction << ")\n";
    return exit_status::bad_input;
  }
  const std::vector<Direction>& directions = *requested;
  if (options.jobs < 0 || options.jobs > 1024) {  // as the study's [report] jobs
    std::cerr << "--jobs must be in [0, 1024] (got " << options.jobs << ")\n";
    return exit_status::bad_input;
  }
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : (study.jobs > 0 ? study.jobs : static_cast<int>(std::thread::hardware_concurrency()));

  refuse_unbounded(estimate_sweep(study, sweep.omegas(), static_cast<int>(directions.size())), study, jobs);
  const SweepSettings settings = sweep_settings(study, sweep.section_points);
  const auto chains = chains_for(*controller, directions, sweep.omegas());
  ProgressLine progress("sweep " + controller->name);
  const auto results = run_sweeps(study.rotor, chains, settings, jobs, [&](int d, int t) { progress.update(d, t); });

  if (options.format == "csv") {
    // The same table as the report's data/<controller>-sweep-<direction>.csv, one header for all chains.
    // With [units], physical columns follow the nondimensional ones (omega_rpm, omega_hz, x_um, y_um).
    const PhysicalUnits* units = study.units ? &*study.units : nullptr;
    for (std::size_t i = 0; i < results.size(); ++i) std::cout << sweep_table_csv(results[i], i == 0, units);
    return 0;
  }
  nlohmann::json out = {{"controller", controller->name}, {"chains", nlohmann::json::array()}};
  for (const ChainResult& chain : results) {
    const Onset onset = find_onset(study.rotor, chain, settings, sweep.onset_tol);
    nlohmann::json speeds = nlohmann::json::array();
    for (const SpeedResult& s : chain.speeds) {
      speeds.push_back(speed_json(s));
      if (study.units) speeds.back()["physical"] = physical_speed_json(*study.units, study.rotor, s);
    }
    out["chains"].push_back({{"direction", to_string(chain.spec.direction)},
                             {"onset", onset_json(onset)},
                             {"intervals", intervals_json(regime_intervals(chain))},
                             {"seconds", chain.seconds},
                             {"speeds", speeds}});
  }
  std::cout << out.dump(2) << '\n';
  return 0;
}

}  // namespace whirl::cli
