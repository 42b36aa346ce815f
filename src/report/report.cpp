#include "report/report.hpp"

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "render/cairo_renderer.hpp"
#include "render/renderer3d.hpp"
#include "report/comparison.hpp"
#include "report/handout.hpp"
#include "report/html.hpp"
#include "report/junit.hpp"
#include "report/page_context.hpp"
#include "report/provenance.hpp"
#include "report/report_figures.hpp"
#include "report/runs.hpp"
#include "report/summary.hpp"
#include "report/summary_markdown.hpp"

#ifndef WHIRL_SOURCE_DIR
#define WHIRL_SOURCE_DIR "."
#endif

namespace whirl {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

bool has_templates(const fs::path& dir) { return fs::is_regular_file(dir / "report.html.mustache"); }

// ".<name><suffix><pid>": a hidden sibling of the target. (Built by append: GCC 12's -Wrestrict misfires
// on `"." + string`.)
fs::path sibling(const fs::path& target, const char* suffix) {
  std::string name(".");
  name.append(target.filename().string()).append(suffix).append(std::to_string(getpid()));
  return (target.has_parent_path() ? target.parent_path() : fs::path(".")) / name;
}

// A temporary folder beside the target, removed unless released (renamed into place).
class StagingDirectory {
 public:
  explicit StagingDirectory(const fs::path& target) {
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code error;
    fs::create_directories(parent, error);
    if (error) throw ReportInputError("--out " + target.string() + ": cannot create " + parent.string() + " (" + error.message() + ")");
    path_ = sibling(target, ".tmp-");
    fs::remove_all(path_, error);
    if (!fs::create_directory(path_, error) || error)
      throw ReportInputError("--out " + target.string() + ": cannot write in " + parent.string() + " (" +
                             (error ? error.message() : std::string("permission denied")) + ")");
    // create_directory can succeed where files cannot be written (read-only mounts): probe.
    std::ofstream probe(path_ / ".probe");
    if (!probe) {
      fs::remove_all(path_, error);
      throw ReportInputError("--out " + target.string() + ": cannot write in " + parent.string());
    }
    probe.close();
    fs::remove(path_ / ".probe", error);
  }
  ~StagingDirectory() {
    if (!released_) {
      std::error_code ignored;
      fs::remove_all(path_, ignored);
    }
  }
  const fs::path& path() const { return path_; }

  // Move the finished report into place: the old one is set aside first and removed only afterwards.
  void publish(const fs::path& target) {
    const fs::path old = sibling(target, ".old-");
    std::error_code error;
    const bool had_old = fs::exists(target);
    if (had_old) {
      fs::remove_all(old, error);
      fs::rename(target, old, error);
      if (error) throw std::runtime_error("cannot move the previous report " + target.string() + " aside: " + error.message());
    }
    fs::rename(path_, target, error);
    if (error) {
      if (had_old) fs::rename(old, target, error);
      throw std::runtime_error("cannot move the report into " + target.string() + ": " + error.message());
    }
    released_ = true;
    if (had_old) fs::remove_all(old, error);
  }

 private:
  fs::path path_;
  bool released_ = false;
};

fs::path executable_directory() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path();
}

void write_text(const fs::path& path, const std::string& text) { write_file(path, text); }

}  // namespace

fs::path find_templates(const std::optional<fs::path>& given) {
  if (given) {
    if (!has_templates(*given)) throw ReportInputError("--templates " + given->string() + ": no report.html.mustache there");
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
  const auto started = Clock::now();
  const fs::path target = options.out ? *options.out : study.path.parent_path() / study.name;
  const fs::path templates = find_templates(options.templates);
  StagingDirectory staging(target);
  const int threads = options.jobs > 0 ? options.jobs
                      : study.jobs > 0 ? study.jobs
                                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  RunOptions run;
  run.threads = threads;
  if (options.use_cache) run.cache_directory = (target.has_parent_path() ? target.parent_path() : fs::path(".")) / ".whirl-cache";
  run.progress = options.progress;
  const StudyResults results = run_study(study, run);
  Provenance provenance = current_provenance(threads);
  provenance.seconds = results.seconds;

  auto start = Clock::now();
  const Comparison comparison = compare_with_paper(study, results);
  auto renderer = options.render_3d ? make_osmesa_renderer() : make_null_renderer();
  const FigureSet figures = make_figures(study, results, staging.path(), *renderer);
  provenance.seconds["figures"] = since(start);

  start = Clock::now();
  const int pages = write_handout(staging.path() / "handout.pdf", study, comparison, figures, provenance.date);
  provenance.seconds["handout"] = since(start);
  // The summary's stage times cannot include the summary and page themselves; the page shows the total.
  provenance.seconds["total"] = since(started);
  const nlohmann::json summary_object = summary_json(study, results, comparison, figures, provenance, pages);
  const std::string summary = summary_object.dump(2) + "\n";
  write_text(staging.path() / "summary.json", summary);
  write_text(staging.path() / "summary.md", summary_markdown(summary_object));
  write_text(staging.path() / "junit.xml", junit_xml(summary_object));
  write_text(staging.path() / "study.toml", study.text);
  const std::string html = render_report_html(page_context(study, results, comparison, figures, provenance, summary), templates);
  write_text(staging.path() / "index.html", html);
  staging.publish(target);

  ReportOutcome outcome;
  outcome.directory = target;
  outcome.seconds = since(started);
  outcome.threads = threads;
  outcome.cache_hits = results.cache_hits;
  outcome.status = summary_object["status"]["overall"].get<std::string>();
  for (const nlohmann::json& c : summary_object["status"]["checks"])
    if (c["status"] == "fail") outcome.failed_checks.push_back(c["name"].get<std::string>() + ": " + c["detail"].get<std::string>());
  return outcome;
}

}  // namespace whirl
