#include "report/report.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "render/cairo_renderer.hpp"
#include "render/output_file.hpp"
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
#include "report/work_estimate.hpp"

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
fs::path sibling(const fs::path& target, const char* suffix, long pid = getpid()) {
  std::string name(".");
  name.append(target.filename().string()).append(suffix).append(std::to_string(pid));
  return target.parent_path() / name;
}

// WHIRL_TEST_KILL_AT=<step>: the tests stop the process at a publishing step, as a kill -9 would.
void test_kill_point(const char* step) {
  const char* at = std::getenv("WHIRL_TEST_KILL_AT");
  if (at && std::strcmp(at, step) == 0) ::raise(SIGKILL);
}

bool process_alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH; }

bool is_report_folder(const fs::path& dir) {
  std::error_code error;
  return fs::is_regular_file(dir / report_marker, error);
}

// Swaps two paths atomically (Linux renameat2); false where the system cannot (then errno says why).
bool exchange_paths(const fs::path& a, const fs::path& b) {
#if defined(__linux__) && defined(RENAME_EXCHANGE)
  if (std::getenv("WHIRL_TEST_NO_RENAME_EXCHANGE")) {
    errno = EINVAL;
    return false;
  }
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  (void)a, (void)b;
  errno = ENOSYS;
  return false;
#endif
}

// A temporary folder beside the target, removed unless released (renamed into place).
class StagingDirectory {
 public:
  explicit StagingDirectory(const fs::path& target, const std::string& origin) {
    const fs::path parent = target.parent_path();
    std::error_code error;
    fs::create_directories(parent, error);
    if (error) throw ReportInputError(origin + ": cannot create " + parent.string() + " (" + error.message() + ")");
    path_ = sibling(target, ".tmp-");
    fs::remove_all(path_, error);
    if (!fs::create_directory(path_, error) || error)
      throw ReportInputError(origin + ": cannot write in " + parent.string() + " (" +
                             (error ? error.message() : std::string("permission denied")) + ")");
    // create_directory can succeed where files cannot be written (read-only mounts): probe.
    try {
      write_output_file(path_ / ".probe", "");
    } catch (const OutputError& e) {
      fs::remove_all(path_, error);
      throw ReportInputError(origin + ": " + e.what());
    }
    fs::remove(path_ / ".probe", error);
  }
  ~StagingDirectory() {
    if (!released_) {
      std::error_code ignored;
      fs::remove_all(path_, ignored);
    }
  }
  const fs::path& path() const { return path_; }

  // Move the finished (marked) report into place. Where the system can, old and new are exchanged in one
  // atomic step, so there is no moment without a complete report; elsewhere the old one is set aside
  // first (a kill between the two renames is repaired by the next run: recover_interrupted_publish).
  void publish(const fs::path& target) {
    test_kill_point("staged");
    std::error_code error;
    const bool had_old = fs::exists(target, error);
    if (had_old) test_kill_point("set-aside");  // (the exchange sets nothing aside: the same moment)
    if (had_old && exchange_paths(path_, target)) {
      released_ = true;
      test_kill_point("exchanged");
      fs::remove_all(path_, error);  // now the previous report
      test_kill_point("published");
      return;
    }
    const fs::path old = sibling(target, ".old-");
    if (had_old) {
      fs::remove_all(old, error);
      fs::rename(target, old, error);
      if (error) throw std::runtime_error("cannot move the previous report " + target.string() + " aside: " + error.message());
      test_kill_point("between-renames");
    }
    fs::rename(path_, target, error);
    if (error) {
      const std::string reason = error.message();
      if (had_old) fs::rename(old, target, error);
      throw std::runtime_error("cannot move the report into " + target.string() + ": " + reason);
    }
    released_ = true;
    test_kill_point("exchanged");
    if (had_old) fs::remove_all(old, error);
    test_kill_point("published");
  }

 private:
  fs::path path_;
  bool released_ = false;
};

// ".NAME.tmp-PID" / ".NAME.old-PID" → PID, else -1.
long staging_owner(const std::string& entry, const std::string& name, const char* suffix) {
  const std::string prefix = "." + name + suffix;
  if (entry.rfind(prefix, 0) != 0) return -1;
  const std::string digits = entry.substr(prefix.size());
  if (digits.empty() || digits.size() > 12 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(digits);
}

// Folders a dead whirl left beside the target: an unfinished staging folder (.NAME.tmp-PID) or a previous
// report set aside (.NAME.old-PID). If the target itself is missing (killed between the two renames of the
// fallback), the previous report, else a finished staging folder, is put back first. Live processes'
// folders are left alone.
void recover_interrupted_publish(const fs::path& target) {
  const std::string name = target.filename().string();
  std::vector<std::pair<fs::path, bool>> stale;  // path, is an old (set-aside) report
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(target.parent_path(), error)) {
    const std::string entry_name = entry.path().filename().string();
    for (const char* suffix : {".tmp-", ".old-"}) {
      const long pid = staging_owner(entry_name, name, suffix);
      if (pid > 0 && pid != getpid() && !process_alive(pid))
        stale.emplace_back(entry.path(), std::string(suffix) == ".old-");
    }
  }
  if (!fs::exists(target, error)) {
    std::stable_sort(stale.begin(), stale.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    for (const auto& [path, old] : stale)
      if (is_report_folder(path)) {
        fs::rename(path, target, error);
        if (!error) break;
      }
  }
  for (const auto& [path, old] : stale) fs::remove_all(path, error);
}

bool is_within(const fs::path& inner, const fs::path& outer) {  // both canonical: inner == outer or below it
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}

// whirl replaces only what it wrote: checked before any computation.
void check_target(const fs::path& target, const fs::path& study_path, const fs::path& cache, const std::string& origin) {
  std::error_code error;
  const fs::path real = fs::weakly_canonical(target, error);
  const fs::path study_dir = fs::weakly_canonical(fs::absolute(study_path).parent_path(), error);
  const fs::path cwd = fs::current_path(error);
  if (real == real.root_path()) throw ReportInputError(origin + ": refusing to write a report over the root folder");
  if (is_within(study_dir, real))
    throw ReportInputError(origin + ": refusing to replace " + real.string() + ", which holds the study " +
                           study_path.string() + " (choose a new folder, e.g. " + (real / "report").string() + ")");
  if (is_within(cwd, real))
    throw ReportInputError(origin + ": refusing to replace " + real.string() + ", the current folder or a parent of it");
  const bool in_a_cache = std::any_of(real.begin(), real.end(), [](const fs::path& part) { return part == ".whirl-cache"; });
  if (in_a_cache || real == fs::weakly_canonical(cache, error))
    throw ReportInputError(origin + ": refusing to write a report into the result cache " + real.string());
  if (!fs::exists(real, error)) return;
  if (!fs::is_directory(real, error))
    throw ReportInputError(origin + ": " + real.string() + " is a file, not a report folder; whirl will not replace it");
  if (!is_report_folder(real) && !fs::is_empty(real, error))
    throw ReportInputError(origin + ": " + real.string() + " is not a whirl report folder (no " + report_marker +
                           "); whirl replaces only folders it wrote. Choose a new or empty folder.");
}

// Where the report goes, made absolute and without a trailing "/" or "." so that siblings can be named.
fs::path resolve_target(const fs::path& given) {
  fs::path target = fs::absolute(given).lexically_normal();
  if (!target.has_filename() && target != target.root_path()) target = target.parent_path();
  return target;
}

fs::path executable_directory() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path();
}

void write_text(const fs::path& path, const std::string& text) { write_output_file(path, text); }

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
  const fs::path target = resolve_target(options.out ? *options.out : study.path.parent_path() / study.name);
  const std::string origin = options.out ? "--out " + options.out->string()
                                         : "the report folder " + target.string() + " (from report.name)";
  const fs::path cache = target.parent_path() / ".whirl-cache";
  check_target(target, study.path, cache, origin);
  const fs::path templates = find_templates(options.templates);
  check_templates(templates);
  recover_interrupted_publish(target);
  check_target(target, study.path, cache, origin);  // what recovery put back must be whirl's too
  const int threads = options.jobs > 0 ? options.jobs
                      : study.jobs > 0 ? study.jobs
                                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  refuse_unbounded(estimate_report(study), study, threads);
  StagingDirectory staging(target, origin);
  RunOptions run;
  run.threads = threads;
  if (options.use_cache) run.cache_directory = cache;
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
  const int pages = write_handout(staging.path() / "handout.pdf", study, comparison, figures, provenance.date, provenance.commit);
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
  // The marker goes last: a folder that has it is a complete report.
  write_text(staging.path() / report_marker, nlohmann::json{{"schema_version", report_schema_version}, {"study", study.name}}.dump() + "\n");
  staging.publish(target);

  ReportOutcome outcome;
  outcome.directory = target;
  outcome.seconds = since(started);
  outcome.threads = threads;
  outcome.cache_hits = results.cache_hits;
  outcome.cache_discarded = results.cache_discarded;
  outcome.cache_discard_reason = results.cache_discard_reason;
  outcome.status = summary_object["status"]["overall"].get<std::string>();
  for (const nlohmann::json& c : summary_object["status"]["checks"])
    if (c["status"] == "fail") outcome.failed_checks.push_back(c["name"].get<std::string>() + ": " + c["detail"].get<std::string>());
  return outcome;
}

}  // namespace whirl
