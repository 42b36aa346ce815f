// whirl report STUDY.toml [--out DIR] [--jobs N] [--no-cache] [--templates DIR] [--check] [--set KEY=VALUE]...
#include <iostream>

#include <thread>

#include "base/number_text.hpp"
#include "cli/commands.hpp"

#include "cli/exit_status.hpp"
#include "output/html.hpp"
#include "output/report.hpp"
#include "pipeline/census_stage.hpp"
#include "pipeline/map_ranks.hpp"
#include "pipeline/map_stage.hpp"
#include "study/study.hpp"

namespace whirl::cli {

int run_report_command(const ReportCommandOptions& options) {
  if (options.jobs < 0 || options.jobs > 1024) {  // as the study's [report] jobs
    std::cerr << "--jobs must be in [0, 1024] (got " << options.jobs << ")\n";
    return exit_status::bad_input;
  }
  const Study study = load_study(options.study, options.overrides);
  const std::vector<MapSpec> maps = study_maps(study);  // every [[map]] validated before anything runs
  // Under mpirun: help rank 0 with the maps' chains and the census, in the order rank 0 runs them, then stop.
  if (rank_index() != 0) {
    const int threads = options.jobs > 0 ? options.jobs
                        : study.jobs > 0 ? study.jobs
                                         : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    run_map_worker(maps, threads);
    run_census_worker(study, threads);
    return 0;
  }
  ReportOptions report;
  if (!options.out.empty()) report.out = options.out;
  if (!options.templates.empty()) report.templates = options.templates;
  report.jobs = options.jobs;
  report.use_cache = !options.no_cache;
  report.force = options.force;
  ProgressLine progress("report");
  report.progress = [&](const std::string& stage, int done, int total) { progress.update(done, total, stage); };
  try {
    const ReportOutcome outcome = write_report(study, report);
    if (outcome.cache_discarded > 0)
      std::cerr << "whirl: warning: discarded " << outcome.cache_discarded
                << " result-cache entries that failed their check and recomputed them (first: "
                << outcome.cache_discard_reason << ")\n";
    std::cerr << "whirl report: " << study.name << " in " << fixed(outcome.seconds, 1) << " s on " << outcome.threads
              << " threads (" << outcome.cache_hits << " cached results reused)\n";
    std::cout << (outcome.directory / "index.html").string() << '\n';
    if (options.check && outcome.status == CheckStatus::fail) {
      std::cerr << "whirl report --check: " << outcome.failed_checks.size() << " check"
                << (outcome.failed_checks.size() == 1 ? "" : "s") << " failed (see "
                << (outcome.directory / "summary.md").string() << "):\n";
      for (const std::string& f : outcome.failed_checks) std::cerr << "  " << f << '\n';
      return exit_status::check_failed;
    }
  } catch (const ReportInputError& e) {
    std::cerr << e.what() << '\n';
    return exit_status::bad_input;
  } catch (const TemplateError& e) {
    std::cerr << e.what() << '\n';
    return exit_status::bad_input;
  }
  return 0;
}

}  // namespace whirl::cli
