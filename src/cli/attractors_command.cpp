// whirl attractors STUDY.toml --controller NAME --omega W|FROM:TO:COUNT [--starts N] [--format csv|json]
//                  [--jobs N] [--out DIR] [--set KEY=VALUE]...
// (also under mpirun -np N: speeds dealt over the ranks, rank 0 prints and writes)
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "analysis/attractor_census.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "output/census_output.hpp"
#include "output/publish.hpp"
#include "pipeline/map_ranks.hpp"
#include "pipeline/work_estimate.hpp"
#include "render/output_file.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"
#include "study/study_schema.hpp"

namespace whirl::cli {

namespace {

// "W" or "FROM:TO:COUNT"; nullopt (with `error`) for anything else.
std::optional<std::vector<double>> census_speeds(const std::string& text, std::string& error) {
  if (text.find(':') != std::string::npos) {
    const std::optional<GridRange> range = parse_omega_range(text, error);
    if (!range) return std::nullopt;
    return range->values();
  }
  std::size_t used = 0;
  double omega = 0.0;
  try {
    omega = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || option_problem("--omega", omega)) {
    error = "--omega must be a speed W in [0.001, 1000] or FROM:TO:COUNT (got " + text + ")";
    return std::nullopt;
  }
  return std::vector<double>{omega};
}

}  // namespace

int run_attractors_command(const AttractorsOptions& options) {
  const Study study = load_study(options.study, options.overrides);
  const ControllerSpec* controller = study.find_controller(options.controller);
  if (!controller) {
    std::cerr << options.study << ": --controller " << options.controller << " is not a controller of the study\n";
    return exit_status::bad_input;
  }
  std::string error;
  const std::optional<std::vector<double>> omegas = census_speeds(options.omega, error);
  if (!omegas) {
    std::cerr << error << '\n';
    return exit_status::bad_input;
  }
  CensusSettings settings = study.attractors.census;
  if (options.starts) {
    if (const auto problem = option_problem("--starts", *options.starts)) {
      std::cerr << *problem << '\n';
      return exit_status::bad_input;
    }
    settings.starts = *options.starts;
  }
  if (options.jobs < 0 || options.jobs > 1024) {
    std::cerr << "--jobs must be in [0, 1024] (got " << options.jobs << ")\n";
    return exit_status::bad_input;
  }
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : (study.jobs > 0 ? study.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  // The worst case: every start a sweep speed that runs its whole transient cap.
  refuse_unbounded(estimate_sweep(study, *omegas, settings.starts + 2), study, jobs * rank_count());

  const bool writer = rank_index() == 0;
  OutputFolder output("attractors", options.out, {study_folder(study.path)}, "--out " + options.out, options.force,
                      writer);
  const SweepSettings sweep = sweep_settings(study, study.sweep.section_points);
  const auto extra = census_extra_starts(study, *controller, *omegas);
  const std::vector<std::string> records =
      run_tasks_on_ranks(omegas->size(), jobs, [&](const std::vector<std::size_t>& tasks) {
        std::vector<double> mine;
        std::vector<std::vector<CensusStart>> mine_extra;
        for (std::size_t t : tasks) mine.push_back((*omegas)[t]), mine_extra.push_back(extra[t]);
        std::vector<std::string> out;
        for (const SpeedCensus& c :
             rotor_censuses(study.rotor, controller->gains, mine, mine_extra, sweep, settings, jobs))
          out.push_back(encode_census(c));
        return out;
      });
  if (!writer) return 0;
  std::vector<SpeedCensus> speeds;
  for (const std::string& r : records) speeds.push_back(decode_census(r));
  const CensusResult census = finish_census(controller->name, settings, study.attractors.limits, std::move(speeds));
  const std::string csv = census_csv(census);
  const std::string json = census_json(census).dump(2) + "\n";
  if (output.wanted()) {
    write_output_file(output.staging() / (controller->name + "-attractors.csv"), csv);
    write_output_file(output.staging() / (controller->name + "-attractors.json"), json);
    output.publish(study.name);
  }
  std::cout << (options.format == "json" ? json : csv);
  return 0;
}

}  // namespace whirl::cli
