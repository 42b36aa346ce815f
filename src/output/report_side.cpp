// Reading one side of `whirl diff`: a report folder (summary.json, study.toml, data/*-sweep-*.csv) or a bare
// summary.json, refused with the file's name when it is not a whirl summary of this schema version.
#include "output/report_diff.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/strings.hpp"
#include "report/status.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"

namespace whirl {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* sweep_header = "omega,direction,class,period,x,y";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DiffInputError(path.string() + ": cannot read (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw DiffInputError(path.string() + ": read error");
  return text.str();
}

// The whole field as a finite number, or nothing.
std::optional<double> parse_number(const std::string& field) {
  if (field.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (end != field.c_str() + field.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

SweepTable parse_sweep_csv(const std::string& text, const std::string& name) {
  SweepTable table;
  std::istringstream in(text);
  std::string line;
  int number = 1;
  // A study with [units] appends physical columns (omega_rpm, …, docs/interfaces.md); the first six are the same.
  if (!std::getline(in, line) || !(line == sweep_header || line.starts_with(std::string(sweep_header) + ",")))
    throw DiffInputError(name + ":1: not a sweep table (the header must read " + sweep_header + ")");
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line, ',');
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (f.size() < 6)
      throw DiffInputError(where + "expected 6 fields (" + sweep_header + "), got " + std::to_string(f.size()));
    const std::optional<double> omega = parse_number(f[0]);
    if (!omega || *omega <= 0.0) throw DiffInputError(where + "omega must be a number > 0 (got " + f[0] + ")");
    if (f[2].empty()) throw DiffInputError(where + "class is empty");
    ResponseClass cls;
    try {
      cls = parse_response_class(f[2]);
    } catch (const std::invalid_argument&) {
      throw DiffInputError(where + "class " + f[2] + " is not a response class (period-n, quasi-periodic, chaotic, " +
                           "struck-stator, diverged, unresolved)");
    }
    const std::optional<Direction> direction = direction_named(f[1]);
    if (!direction) throw DiffInputError(where + "direction must be up or down (got " + f[1] + ")");
    if (table.speeds.empty()) table.direction = *direction;
    if (*direction != table.direction)
      throw DiffInputError(where + "direction " + f[1] + " differs from the table's " + to_string(table.direction));
    if (table.speeds.empty() || table.speeds.back().omega != *omega) table.speeds.push_back({*omega, cls, {}});
    SweepSpeed& speed = table.speeds.back();
    if (speed.response_class != cls)
      throw DiffInputError(where + "class " + f[2] + " differs from the class of the rows before it at the same speed");
    if (f[4].empty() && f[5].empty()) continue;  // a speed without section points (struck the stator)
    const std::optional<double> x = parse_number(f[4]), y = parse_number(f[5]);
    if (!x || !y) throw DiffInputError(where + "x and y must be numbers (got " + f[4] + ", " + f[5] + ")");
    speed.points.push_back({*x, *y});
  }
  return table;
}

ReportSide load_report_side(const fs::path& path) {
  ReportSide side;
  side.path = path;
  std::error_code error;
  fs::path summary_path = path;
  const bool folder = fs::is_directory(path, error);
  if (folder) summary_path = path / "summary.json";
  if (!fs::is_regular_file(summary_path, error))
    throw DiffInputError(
        summary_path.string() + ": " +
        (fs::exists(path, error) ? "not found (a report folder has summary.json)" : "no such file or folder"));
  const std::string text = read_text(summary_path);
  try {
    side.summary = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw DiffInputError(summary_path.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!side.summary.is_object() || !side.summary.contains("controllers") || !side.summary["controllers"].is_object())
    throw DiffInputError(summary_path.string() + ": not a whirl summary.json (no \"controllers\" object)");
  const json& version = side.summary.contains("schema_version") ? side.summary["schema_version"] : json();
  if (!version.is_number_integer() || version.get<long long>() != summary_schema_version)
    throw DiffInputError(summary_path.string() + ": schema_version " +
                         (version.is_null() ? "missing" : version.dump()) + "; this whirl reads schema_version " +
                         std::to_string(summary_schema_version) +
                         " (render both reports with the same whirl, or update the reference)");
  for (const auto& [name, c] : side.summary["controllers"].items()) {
    // Controller names make file names (data/NAME-sweep-up.csv, NAME-diff-bifurcation-x.svg): the study's rule.
    if (const auto problem = controller_name_problem(name))
      throw DiffInputError(summary_path.string() + ": controllers: " + *problem);
    if (!c.is_object() || !c.contains("onset") || !c["onset"].is_object())
      throw DiffInputError(summary_path.string() + ": controllers." + name + ".onset must be an object");
  }
  if (!folder) return side;
  if (fs::is_regular_file(path / "study.toml", error)) side.study_text = read_text(path / "study.toml");
  for (const auto& [name, c] : side.summary["controllers"].items())
    for (const Direction direction : {Direction::up, Direction::down}) {
      const fs::path csv = path / "data" / (name + "-sweep-" + to_string(direction) + ".csv");
      if (!fs::is_regular_file(csv, error)) continue;
      SweepTable table = parse_sweep_csv(read_text(csv), csv.string());
      if (table.direction != direction && !table.speeds.empty())
        throw DiffInputError(csv.string() + ": rows say direction " + to_string(table.direction) + ", the file name " +
                             to_string(direction));
      table.controller = name;
      table.direction = direction;
      side.sweeps.push_back(std::move(table));
      side.has_sweeps = true;
    }
  return side;
}

}  // namespace whirl
