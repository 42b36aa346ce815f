// The subcommands. Each returns the process exit status: 0 done, 1 failure, 2 bad input, 3 `report --check`
// found a failed check, 4 `diff` found drift beyond tolerance.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/stopwatch.hpp"

namespace whirl::cli {

struct OrbitOptions {
  std::string study;
  std::string controller;
  double omega = 0.0;
  std::string format = "json";
  std::vector<std::string> overrides;
};

struct RunupOptions {
  std::string study;
  std::string controller;
  std::string omega;  // FROM:TO; empty with rate empty: the study's [[runup]] tables of the controller
  std::string rate;   // R[,R…]
  std::string format = "json";
  int samples_per_period = 16;
  int branch_speeds = 0;
  std::string out;     // empty: no files
  bool force = false;  // --force: replace an --out holding files whirl did not write
  std::vector<std::string> overrides;
};

struct DropOptions {
  std::string study;
  std::string controller;
  std::optional<double> omega;  // unset: the study's drop.omega
  std::string format = "json";
  std::string out;     // empty: no files
  bool force = false;  // --force: replace an --out holding files whirl did not write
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

struct MapOptions {
  std::string study;
  std::string controller;
  std::string param;      // KEY=FROM:TO:COUNT
  std::string omega;      // FROM:TO:COUNT, empty: the study's [sweep]
  std::string direction;  // up | down | both, empty: the study's directions
  std::string format = "csv";
  std::string out;  // empty: no files, only standard output
  bool force = false;
  int jobs = 0;
  std::vector<std::string> overrides;
};

struct AttractorsOptions {
  std::string study;
  std::string controller;
  std::string omega;          // W or FROM:TO:COUNT
  std::optional<int> starts;  // unset: the study's attractors.starts
  std::string format = "csv";
  std::string out;  // empty: no files, only standard output
  bool force = false;
  int jobs = 0;
  std::vector<std::string> overrides;
};

struct ReportCommandOptions {
  std::string study;
  std::string out;        // empty: reports/<name>/ beside the study
  std::string templates;  // empty: installed or source-tree templates
  int jobs = 0;
  bool no_cache = false;
  bool check = false;  // --check: exit 3 when the overall status is fail
  bool force = false;  // --force: replace an --out holding files whirl did not write
  std::vector<std::string> overrides;
};

struct DiffOptions {
  std::string old_report, new_report;  // report folders or summary.json files
  std::string format = "md";           // md | json
  std::optional<double> tolerance;     // unset: the study's paper.onset_tolerance (NEW's, else OLD's), else 0.01
  std::string out;                     // empty: no files, only standard output
  bool force = false;
};

int run_attractors_command(const AttractorsOptions& options);
int run_diff_command(const DiffOptions& options);
int run_map_command(const MapOptions& options);
int run_orbit_command(const OrbitOptions& options);
int run_report_command(const ReportCommandOptions& options);
int run_sweep_command(const SweepOptions& options);
int run_runup_command(const RunupOptions& options);
int run_drop_command(const DropOptions& options);

// A terminal progress line on stderr: speeds done / total, rate, ETA. Silent when stderr is not a tty.
class ProgressLine {
 public:
  explicit ProgressLine(std::string label);
  ~ProgressLine();
  void update(int done, int total, const std::string& stage = "");

 private:
  std::string label_;
  bool enabled_;
  Stopwatch clock_;     // the line's own time: seconds since it was made
  double start_ = 0.0;  // of the current stage, on clock_
  double last_print_ = -1.0;
  std::string stage_;
};

}  // namespace whirl::cli
