// whirl diff OLD NEW: what changed between two reports (two report folders, or two summary.json files),
// for a CI step that gates a commit. Compared: the onset per controller and direction, the onset delay,
// the paper claims whose verdict changed and — from the data/<controller>-sweep-<direction>.csv tables of
// both sides — the speeds whose response class changed (as ranges) and the largest section-point drift
// among speeds of equal class. Drift beyond the tolerance is what makes `whirl diff` exit 4: an onset or
// the delay moving by more than it (or appearing, or vanishing), or the section points of a periodic
// response moving by more than it. Class and verdict changes are listed; they are consequences of those.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/direction.hpp"
#include "analysis/response_class.hpp"

namespace whirl {

// A side that cannot be read or is not a whirl report (exit status 2); what() names the path.
class DiffInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SweepSpeed {  // one speed of a sweep table, its section points in file order
  double omega = 0.0;
  ResponseClass response_class;
  std::vector<std::array<double, 2>> points;  // (x, y); none for a speed that struck the stator
};

struct SweepTable {  // read from data/<controller>-sweep-<direction>.csv
  std::string controller;
  Direction direction = Direction::up;
  std::vector<SweepSpeed> speeds;  // file order (an upward sweep ascends, a downward one descends)
};

struct ReportSide {            // filled by load_report_side
  std::filesystem::path path;  // as given on the command line
  nlohmann::json summary;      // summary.json, checked to be a whirl summary
  bool has_sweeps = false;     // false: a bare summary.json, or a folder without data/
  std::vector<SweepTable> sweeps;
};

// A report folder (its summary.json and data/*-sweep-*.csv) or a bare summary.json. Throws DiffInputError.
ReportSide load_report_side(const std::filesystem::path& path);

// One sweep table as `whirl sweep --format csv` prints it; `name` is used in error messages.
SweepTable parse_sweep_csv(const std::string& text, const std::string& name);

struct OnsetDrift {
  std::string controller, label;
  Direction direction = Direction::up;
  std::optional<double> old_onset, new_onset;  // none: synchronous over that side's whole sweep
  bool beyond = false;                         // moved by more than the tolerance, appeared or vanished
};

struct DelayDrift {
  std::optional<double> old_delay, new_delay;
  bool beyond = false;
};

struct VerdictChange {  // a paper claim judged differently
  std::string id, name, old_verdict, new_verdict;
};

struct ClassChange {  // consecutive compared speeds with the same change of class
  std::string controller;
  Direction direction = Direction::up;
  double from = 0.0, to = 0.0;
  int speeds = 0;
  ResponseClass old_class, new_class;
};

struct PointDrift {  // the largest section-point drift of one sweep, equal classes only
  std::string controller;
  Direction direction = Direction::up;
  ResponseClass response_class;
  double omega = 0.0;
  double distance = 0.0;  // Hausdorff distance between the two speeds' (x, y) point sets
  bool periodic = false;  // only a periodic response has points that must not move
  bool beyond = false;
};

struct ReportDiff {  // filled by diff_reports
  std::string old_name, new_name;
  double tolerance = 0.0;
  std::vector<OnsetDrift> onsets;   // only the onsets that differ
  std::optional<DelayDrift> delay;  // set when the delay differs
  std::vector<VerdictChange> verdicts;
  std::vector<ClassChange> classes;
  std::vector<PointDrift> points;  // per sweep of both sides, when the points moved at all
  int compared_speeds = 0;         // speeds present in the sweep tables of both sides
  std::vector<std::string> notes;  // what could not be compared, and why

  bool beyond_tolerance() const;
  bool empty() const;  // nothing differs (notes aside)
};

ReportDiff diff_reports(const ReportSide& old_side, const ReportSide& new_side, double tolerance);

// --tolerance's default: NEW's status.onset_tolerance, else OLD's, else 0.01.
double default_tolerance(const ReportSide& old_side, const ReportSide& new_side);

std::string diff_markdown(const ReportDiff& diff);  // findings first, then one table per kind of change
nlohmann::json diff_json(const ReportDiff& diff);

}  // namespace whirl
