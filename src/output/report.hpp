// whirl report: from a study to DIR/index.html, handout.pdf, summary.json, figures/ and data/ (docs/interfaces.md,
// §5). Output is assembled in a temporary folder beside DIR and renamed into place only when complete, so
// a failed or interrupted run leaves the previous report untouched.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "output/publish.hpp"
#include "report/status_report.hpp"
#include "study/study.hpp"

namespace whirl {

struct ReportOptions {
  std::optional<std::filesystem::path> out;        // default: reports/<name>/ beside the study file
  int jobs = 0;                                    // 0: the study's [report] jobs, else all cores
  bool use_cache = true;                           // --no-cache: recompute everything
  std::optional<std::filesystem::path> templates;  // --templates DIR
  bool render_3d = true;                           // false: the null 3D renderer (tests)
  bool force = false;                              // --force: replace DIR with files whirl did not write
  std::function<void(const std::string& stage, int done, int total)> progress;
};

struct ReportOutcome {
  std::filesystem::path directory;  // where the report now is
  double seconds = 0.0;
  int threads = 1;
  int cache_hits = 0;
  int cache_discarded = 0;                         // cache entries that failed their check and were recomputed
  std::string cache_discard_reason;                // the first of them and why
  CheckStatus status = CheckStatus::not_compared;  // the comparison's overall status (as summary.json's)
  std::vector<std::string> failed_checks;          // "name: detail" of each failed check, for `report --check`
};

ReportOutcome write_report(const Study& study, const ReportOptions& options);

// Where templates are found: --templates, else next to an installed binary (../share/whirl/templates),
// else the source tree. Throws ReportInputError when none has report.html.mustache.
std::filesystem::path find_templates(const std::optional<std::filesystem::path>& given);

}  // namespace whirl
