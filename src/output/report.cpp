#include "output/report.hpp"

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "base/stopwatch.hpp"
#include "output/handout.hpp"
#include "output/html.hpp"
#include "output/junit.hpp"
#include "output/machine.hpp"
#include "output/page_context.hpp"
#include "output/paper_figure_set.hpp"
#include "output/publish.hpp"
#include "output/report_figures.hpp"
#include "output/summary.hpp"
#include "output/summary_markdown.hpp"
#include "pipeline/provenance.hpp"
#include "pipeline/runs.hpp"
#include "pipeline/work_estimate.hpp"
#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"
#include "render/renderer3d.hpp"
#include "report/comparison.hpp"

#ifndef WHIRL_SOURCE_DIR
#define WHIRL_SOURCE_DIR "."
#endif

namespace whirl {

namespace fs = std::filesystem;

namespace {

bool has_templates(const fs::path& dir) { return fs::is_regular_file(dir / "report.html.mustache"); }

fs::path executable_directory() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path();
}

}  // namespace

fs::path find_templates(const std::optional<fs::path>& given) {
  if (given) {
    if (!has_templates(*given))
      throw ReportInputError("--templates " + given->string() + ": no report.html.mustache there");
    return *given;
  }
  const fs::path installed = executable_directory() / ".." / "share" / "whirl" / "templates";
  if (has_templates(installed)) return fs::weakly_canonical(installed);
  const fs::path source = fs::path(WHIRL_SOURCE_DIR) / "templates";
  if (has_templates(source)) return source;
  throw ReportInputError("cannot find the report templates (looked in " + installed.string() + " and " +
                         source.string() + "); pass --templates DIR");
}

ReportOutcome write_report(const Study& study, const ReportOptions& options) {
  const Stopwatch total;
  const fs::path given = options.out ? *options.out : study.path.parent_path() / study.name;
  const std::string origin = options.out
                                 ? "--out " + options.out->string()
                                 : "the report folder " + resolve_output_folder(given).string() + " (from report.name)";
  const fs::path templates = find_templates(options.templates);
  check_templates(templates);
  const int threads = options.jobs > 0 ? options.jobs
                      : study.jobs > 0 ? study.jobs
                                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // DIR checked (and its staging folder made) before any computation; published whole at the end.
  OutputFolder output("report", given, {study_folder(study.path)}, origin, options.force);
  const fs::path& target = output.target();
  const fs::path cache = target.parent_path() / ".whirl-cache";
  refuse_unbounded(estimate_report(study), study, threads);
  const fs::path& staging = output.staging();
  RunOptions run;
  run.threads = threads;
  if (options.use_cache) run.cache_directory = cache;
  run.progress = options.progress;
  const StudyResults results = run_study(study, run);
  Provenance provenance = current_provenance(threads);
  provenance.seconds = results.seconds;

  Stopwatch stage;
  // Units, bearing loads and the AMB standards: read from the results above (output/machine.hpp).
  const MachineReport machine = machine_report(study, results, threads);
  provenance.seconds["machine"] = stage.lap();
  const Comparison comparison = compare_with_paper(study, results, &machine);
  auto renderer = options.render_3d ? make_osmesa_renderer() : make_null_renderer();
  FigureSet figures = make_figures(study, results, staging, *renderer, threads, &machine);
  figures.paper_set = write_paper_figure_set(study, results, comparison.paper_figures, staging, *renderer, threads);
  const std::vector<MachineTable> machine_data = machine_tables(study, results, machine);
  for (const MachineTable& t : machine_data) write_output_file(staging / "data" / t.file, t.text);
  provenance.seconds["figures"] = stage.lap();

  const int pages = write_handout(staging / "handout.pdf", study, comparison, figures, provenance.date,
                                  provenance.commit, nullptr, machine_sheet_blocks(study, machine));
  provenance.seconds["handout"] = stage.seconds();
  // The summary's stage times cannot include the summary and page themselves; the page shows the total.
  provenance.seconds["total"] = total.seconds();
  nlohmann::json summary_object = summary_json(study, results, comparison, figures, provenance, pages);
  summary_object["bearing"] = machine_summary(study, machine);
  summary_object["transients"] = transient_summary(comparison.transients);
  const std::string summary = summary_object.dump(2) + "\n";
  write_output_file(staging / "summary.json", summary);
  write_output_file(staging / "summary.md", summary_markdown(summary_object));
  write_output_file(staging / "junit.xml", junit_xml(summary_object));
  write_output_file(staging / "study.toml", study.text);
  nlohmann::json page = page_context(study, results, comparison, figures, provenance, summary);
  page["machine"] = machine_context(study, machine, machine_data);
  if (!comparison.transients.empty()) page["transients"] = transient_context(comparison.transients);
  const std::string html = render_report_html(page, templates);
  write_output_file(staging / "index.html", html);
  // The marker goes last (publish writes it): a folder that has it is a complete report.
  output.publish(study.name);

  ReportOutcome outcome;
  outcome.directory = target;
  outcome.seconds = total.seconds();
  outcome.threads = threads;
  outcome.cache_hits = results.cache_hits;
  outcome.cache_discarded = results.cache_discarded;
  outcome.cache_discard_reason = results.cache_discard_reason;
  outcome.status = comparison.status.overall;
  for (const Check& c : comparison.status.checks)
    if (c.status == CheckStatus::fail || c.status == CheckStatus::unexpected_pass)
      outcome.failed_checks.push_back(c.name + ": " + c.detail);
  return outcome;
}

}  // namespace whirl
