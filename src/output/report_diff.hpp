// whirl diff OLD NEW: what changed between two reports (two report folders, or two summary.json files),
// for a CI step that gates a commit. It opens with what differs in the inputs (study keys, overrides,
// parameters, numerics revision, whirl version, commit) — the causes, listed, never gated — and then
// compares every kind of verdict the report states, each with its stated tolerance:
//   onsets          per controller and direction, within T in Ω (appearing or vanishing is a change)
//   delay           the onset delay, within T in Ω
//   envelope        the operating envelope's bands per controller, direction and regime, and its hysteresis
//                   bands: edges within T in Ω, every other field generically (integers and text exactly,
//                   other numbers within T), so fields added to a band later are compared too
//   classes         per speed of every sweep direction (data/*-sweep-*.csv), class and period exactly; the
//                   speeds whose class changed, grouped into bands of consecutive speeds
//   section-points  the largest drift of a periodic response's section points, within T in units of g0
//   claims          each check's status (pass, fail, expected-fail, …), exactly
//   maps            each map's onset curve per direction and map value, within T in Ω
//   details         each detail speed's class and period exactly, multipliers and largest radius within T
//   paper-figures   each paper figure's verdict and our class there, and the onset attribution, exactly
//   findings        each finding's status, exactly
// T is --tolerance, else OLD's status.onset_tolerance, else 0.01 — never NEW's, which is under test.
// Every kind has a row, also when nothing differs ("envelope: no change"); a change beyond tolerance in
// any kind is what makes `whirl diff` exit 4. Kinds a bare summary.json cannot give (classes, section
// points) are "not compared", with the reason — and a diff that could not compare everything exits 4 too:
// what was not compared is never "no change".
//   details also compares each controller's Mathieu verdict (stable exactly, largest multiplier within T).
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
  nlohmann::json summary;      // summary.json, checked to be a whirl summary of this schema version
  bool has_sweeps = false;     // false: a bare summary.json, or a folder without data/
  std::vector<SweepTable> sweeps;
  std::optional<std::string> study_text;  // the folder's study.toml, as the report ran it
};

// A report folder (its summary.json, data/*-sweep-*.csv and study.toml) or a bare summary.json.
// Throws DiffInputError naming the file.
ReportSide load_report_side(const std::filesystem::path& path);

// One sweep table as `whirl sweep --format csv` prints it; `name` is used in error messages.
SweepTable parse_sweep_csv(const std::string& text, const std::string& name);

enum class DiffState { same, within, changed, not_compared };
const char* to_string(DiffState state);  // "no change", "within tolerance", "changed", "not compared"

struct DiffRow {                   // one difference of a kind
  std::vector<std::string> cells;  // the kind's columns, for the Markdown table
  nlohmann::json json;             // the same for diff.json
  bool beyond = false;             // beyond the kind's tolerance: a change
};

struct DiffKind {
  std::string id;        // "onsets", "delay", "envelope", "classes", …
  std::string compared;  // what is compared and how, in words: "per controller and direction, within 0.0100 in Ω"
  std::vector<std::string> columns;
  std::vector<DiffRow> rows;  // what differs (within tolerance or beyond)
  std::string note;           // why it was not compared, or what it could not compare
  bool compared_at_all = true;
  bool partial = false;  // compared, but some of it could not be (the note says what): the diff is incomplete
  DiffState state() const;
  int changes() const;  // rows beyond the tolerance
};

struct InputChange {  // one input that differs: the cause, listed before the consequences
  std::string input;  // "study key controller.pd.p", "override", "numerics revision", "commit", …
  std::string old_value, new_value;
};

struct ReportDiff {  // filled by diff_reports
  std::string old_name, new_name;
  double tolerance = 0.0;
  std::string tolerance_from;  // "--tolerance", "OLD's status.onset_tolerance" or "the default"
  std::vector<InputChange> inputs;
  std::vector<DiffKind> kinds;     // in the order of the header comment, every kind always present
  int compared_speeds = 0;         // speeds present in the sweep tables of both sides
  std::vector<std::string> notes;  // what could not be compared, and why

  bool changed() const;                               // some kind changed beyond its tolerance: exit 4
  std::vector<std::string> uncompared() const;        // kinds not (wholly) compared: exit 4 too, never 0
  std::vector<std::string> changed_kinds() const;     // their ids, in order
  const DiffKind* kind(const std::string& id) const;  // nullptr for an unknown id
};

// The ids of every compared kind, in order.
const std::vector<std::string>& diff_kind_ids();

ReportDiff diff_reports(const ReportSide& old_side, const ReportSide& new_side, double tolerance,
                        const std::string& tolerance_from = "--tolerance");

// The section-point drift: the Hausdorff distance of two point sets, in about linear time in their sizes.
double section_point_distance(const std::vector<std::array<double, 2>>& a, const std::vector<std::array<double, 2>>& b);

// --tolerance's default: OLD's status.onset_tolerance, else 0.01 (NEW, the side under test, never sets it).
double default_tolerance(const ReportSide& old_side);

std::string diff_markdown(const ReportDiff& diff);  // verdict, inputs, one row per kind, then the differences
nlohmann::json diff_json(const ReportDiff& diff);

}  // namespace whirl
