// whirl map STUDY.toml --controller NAME --param KEY=FROM:TO:COUNT [--omega FROM:TO:COUNT]
//           [--direction up|down|both] [--format csv|json] [--jobs N] [--out DIR] [--set KEY=VALUE]...
// (also under mpirun -np N: chains dealt over the ranks, rank 0 prints and writes)
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "analysis/param_map.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "figure/map_figures.hpp"
#include "figure/naming.hpp"
#include "figure/palette.hpp"
#include "output/map_output.hpp"
#include "output/publish.hpp"
#include "pipeline/map_ranks.hpp"
#include "pipeline/map_stage.hpp"
#include "pipeline/work_estimate.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"
#include "study/map_study.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"

namespace whirl::cli {

namespace {

std::size_t controller_index(const Study& study, const std::string& name) {
  for (std::size_t i = 0; i < study.controllers.size(); ++i)
    if (study.controllers[i].name == name) return i;
  return 0;
}

// The map's files into the staging folder `dir` (publishing adds the marker and moves it into place).
void write_map_files(const std::filesystem::path& dir, const Study& study, const MapResult& map) {
  const std::string stem = map_stem(map.spec.controller, map.spec.param.field);
  const ControllerLook look =
      controller_look(controller_index(study, map.spec.controller), study.find_controller(map.spec.controller)->label);
  const Figure figure = regime_map_figure(regime_map_input(map, look));
  RenderOptions options;
  options.dpi = study.figures.dpi;
  for (const std::string& format : study.figures.formats) save_figure(figure, dir / (stem + "." + format), options);
  write_output_file(dir / (stem + ".csv"), map_csv(map));
  write_output_file(dir / (stem + ".json"), map_json(map).dump(2) + "\n");
}

}  // namespace

int run_map_command(const MapOptions& options) {
  const Study study = load_study(options.study, options.overrides);
  if (options.jobs < 0 || options.jobs > 1024) {  // as the study's [report] jobs
    std::cerr << "--jobs must be in [0, 1024] (got " << options.jobs << ")\n";
    return exit_status::bad_input;
  }
  MapRequest request{options.controller, options.param, options.omega, std::nullopt, options.study};
  if (!options.direction.empty()) {
    request.directions = requested_directions(options.direction, {});
    if (!request.directions) {
      std::cerr << "--direction must be up, down or both (got " << options.direction << ")\n";
      return exit_status::bad_input;
    }
  }
  MapResult map;
  map.spec = build_map(study, request);  // StudyError: exit 2 before any computation
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : (study.jobs > 0 ? study.jobs : static_cast<int>(std::thread::hardware_concurrency()));
  // The worst case of the whole map, on every rank's cores together.
  WorkEstimate estimate = estimate_sweep(study, map.spec.omegas, static_cast<int>(map.spec.directions.size()));
  estimate.periods *= static_cast<double>(map.spec.rows.size());
  estimate.work *= static_cast<double>(map.spec.rows.size());
  estimate.core_seconds *= static_cast<double>(map.spec.rows.size());
  refuse_unbounded(estimate, study, jobs * rank_count());

  const bool writer = rank_index() == 0;
  // --out is whirl's own folder, replaced as a whole like a report's (output/publish.hpp): refused before
  // any computation when it is not whirl's to replace; staged beside it and moved into place when complete.
  OutputFolder output("map", options.out, {study_folder(study.path)}, "--out " + options.out, options.force, writer);
  std::optional<ProgressLine> progress;
  if (writer) progress.emplace("map " + map.spec.controller + " × " + map.spec.param.key + " (chains)");
  map.chains = run_map_on_ranks(map.spec, jobs, [&](int done, int total) {
    if (progress) progress->update(done, total);
  });
  if (!writer) return 0;
  progress.reset();
  if (time_varying(study.find_controller(map.spec.controller)->gains.kind))
    map.mathieu_unstable = map_mathieu_unstable(map.spec, jobs);
  map.natural_frequency = map_natural_frequency(map.spec);
  map.study_value = study_value_of(study, map.spec);
  if (output.wanted()) {
    write_map_files(output.staging(), study, map);
    output.publish(study.name);
  }
  if (options.format == "json")
    std::cout << map_json(map).dump(2) << '\n';
  else
    std::cout << map_csv(map);
  return 0;
}

}  // namespace whirl::cli
