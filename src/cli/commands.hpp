// The subcommands of DESIGN §4. Each returns the process exit status: 0 done, 2 bad input, 1 failure.
#pragma once

#include <string>
#include <vector>

namespace whirl::cli {

struct OrbitOptions {
  std::string study;
  std::string controller;
  double omega = 0.0;
  std::string format = "json";
  std::vector<std::string> overrides;
};

struct SweepOptions {
  std::string study;
  std::string controller;
  std::string omega;      // FROM:TO:COUNT, empty: the study's [sweep]
  std::string direction;  // up | down | both, empty: the study's directions
  std::string format = "csv";
  int jobs = 0;
  std::vector<std::string> overrides;
};

struct ReportCommandOptions {
  std::string study;
  std::string out;        // empty: reports/<name>/ beside the study
  std::string templates;  // empty: installed or source-tree templates
  int jobs = 0;
  bool no_cache = false;
  std::vector<std::string> overrides;
};

int run_orbit_command(const OrbitOptions& options);
int run_report_command(const ReportCommandOptions& options);
int run_sweep_command(const SweepOptions& options);

// A terminal progress line on stderr: speeds done / total, rate, ETA. Silent when stderr is not a tty.
class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  ~ProgressLine();
  void update(int done, int total, const std::string& stage = "");

 private:
  std::string label_;
  bool enabled_;
  double start_;
  double last_print_ = -1.0;
  std::string stage_;
};

}  // namespace whirl::cli
