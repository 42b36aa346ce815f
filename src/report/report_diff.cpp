#include "report/report_diff.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "base/number_text.hpp"
#include "report/comparison.hpp"
#include "report/status.hpp"
#include "report/summary_markdown.hpp"
#include "study/run_settings.hpp"

namespace whirl {

namespace fs = std::filesystem;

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

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) out.push_back(field);
  if (!line.empty() && line.back() == separator) out.emplace_back();
  return out;
}

std::optional<double> number_at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* at = &j;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return std::nullopt;
    at = &(*at)[key];
  }
  return at->is_number() ? std::optional<double>(at->get<double>()) : std::nullopt;
}

std::string string_at(const nlohmann::json& j, const char* key, const std::string& fallback = "") {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : fallback;
}

std::string onset_text(const std::optional<double>& v) { return v ? fixed(*v, 4) : "none"; }

bool is_periodic(const ResponseClass& response_class) { return response_class.kind == ResponseKind::periodic; }

double hausdorff(const std::vector<std::array<double, 2>>& a, const std::vector<std::array<double, 2>>& b) {
  const auto directed = [](const auto& from, const auto& to) {
    double worst = 0.0;
    for (const auto& p : from) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& q : to) nearest = std::min(nearest, std::hypot(p[0] - q[0], p[1] - q[1]));
      worst = std::max(worst, nearest);
    }
    return worst;
  };
  return std::max(directed(a, b), directed(b, a));
}

// Claims keyed as their checks are, from summary.json's comparison.claims.
std::map<std::string, nlohmann::json> claims_by_id(const nlohmann::json& summary) {
  std::map<std::string, nlohmann::json> out;
  if (!summary.contains("comparison") || !summary["comparison"].is_object()) return out;
  const nlohmann::json& claims = summary["comparison"].value("claims", nlohmann::json::array());
  if (!claims.is_array()) return out;
  for (const nlohmann::json& c : claims) {
    out[regime_check_id(string_at(c, "controller"), string_at(c, "class"), number_at(c, {"from"}).value_or(0.0),
                        number_at(c, {"to"}).value_or(0.0))] = c;
  }
  return out;
}

const SweepTable* find_sweep(const ReportSide& side, const std::string& controller, Direction direction) {
  for (const SweepTable& t : side.sweeps)
    if (t.controller == controller && t.direction == direction) return &t;
  return nullptr;
}

void compare_sweeps(const SweepTable& old_table, const SweepTable& new_table, double tolerance, ReportDiff& diff) {
  std::vector<const SweepSpeed*> a, b;
  for (const SweepSpeed& s : old_table.speeds) a.push_back(&s);
  for (const SweepSpeed& s : new_table.speeds) b.push_back(&s);
  const auto by_omega = [](const SweepSpeed* x, const SweepSpeed* y) { return x->omega < y->omega; };
  std::sort(a.begin(), a.end(), by_omega);
  std::sort(b.begin(), b.end(), by_omega);
  std::optional<PointDrift> periodic, other;
  std::optional<ClassChange> open;  // the class change being extended over consecutive speeds
  int only_one_side = 0;
  const auto close = [&] {
    if (open) diff.classes.push_back(*open);
    open.reset();
  };
  for (std::size_t i = 0, j = 0; i < a.size() || j < b.size();) {
    if (j == b.size() || (i < a.size() && a[i]->omega < b[j]->omega - 1e-9)) {
      ++only_one_side, ++i;
      continue;
    }
    if (i == a.size() || b[j]->omega < a[i]->omega - 1e-9) {
      ++only_one_side, ++j;
      continue;
    }
    const SweepSpeed& o = *a[i++];
    const SweepSpeed& n = *b[j++];
    ++diff.compared_speeds;
    if (o.response_class != n.response_class) {
      if (open && open->old_class == o.response_class && open->new_class == n.response_class) {
        open->to = n.omega;
        ++open->speeds;
      } else {
        close();
        open = ClassChange{old_table.controller, old_table.direction, n.omega, n.omega, 1,
                           o.response_class,     n.response_class};
      }
      continue;
    }
    close();
    if (o.points.empty() || n.points.empty()) continue;
    const double d = hausdorff(o.points, n.points);
    std::optional<PointDrift>& worst = is_periodic(n.response_class) ? periodic : other;
    if (d > 0.0 && (!worst || d > worst->distance))
      worst = PointDrift{old_table.controller,
                         old_table.direction,
                         n.response_class,
                         n.omega,
                         d,
                         is_periodic(n.response_class),
                         is_periodic(n.response_class) && d > tolerance};
  }
  close();
  for (const auto& w : {periodic, other})
    if (w) diff.points.push_back(*w);
  if (only_one_side > 0)
    diff.notes.push_back(old_table.controller + " " + to_string(old_table.direction) + " sweep: " +
                         std::to_string(only_one_side) + " speeds are on one side's grid only and were not compared");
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
  for (const auto& [name, c] : side.summary["controllers"].items())
    if (!c.is_object() || !c.contains("onset") || !c["onset"].is_object())
      throw DiffInputError(summary_path.string() + ": controllers." + name + ".onset must be an object");
  if (!folder) return side;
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

double default_tolerance(const ReportSide& old_side, const ReportSide& new_side) {
  for (const ReportSide* s : {&new_side, &old_side})
    if (auto t = number_at(s->summary, {"status", "onset_tolerance"}); t && *t > 0.0) return *t;
  return 0.01;
}

bool ReportDiff::beyond_tolerance() const {
  return std::any_of(onsets.begin(), onsets.end(), [](const OnsetDrift& o) { return o.beyond; }) ||
         (delay && delay->beyond) ||
         std::any_of(points.begin(), points.end(), [](const PointDrift& p) { return p.beyond; });
}

bool ReportDiff::empty() const {
  return onsets.empty() && !delay && verdicts.empty() && classes.empty() && points.empty();
}

ReportDiff diff_reports(const ReportSide& old_side, const ReportSide& new_side, double tolerance) {
  ReportDiff diff;
  diff.old_name = old_side.path.string();
  diff.new_name = new_side.path.string();
  diff.tolerance = tolerance;
  const nlohmann::json& old_controllers = old_side.summary["controllers"];
  const nlohmann::json& new_controllers = new_side.summary["controllers"];
  for (const auto& [name, n] : new_controllers.items()) {
    if (!old_controllers.contains(name)) {
      diff.notes.push_back("controller " + name + " is only in NEW");
      continue;
    }
    const nlohmann::json& o = old_controllers[name];
    for (const Direction direction : {Direction::up, Direction::down}) {
      const std::optional<double> a = number_at(o, {"onset", to_string(direction)}),
                                  b = number_at(n, {"onset", to_string(direction)});
      if (a == b) continue;
      const bool beyond = !a || !b || std::abs(*b - *a) > tolerance;
      diff.onsets.push_back({name, string_at(n, "label", name), direction, a, b, beyond});
    }
  }
  for (const auto& [name, o] : old_controllers.items())
    if (!new_controllers.contains(name)) diff.notes.push_back("controller " + name + " is only in OLD");

  const std::optional<double> old_delay = number_at(old_side.summary, {"comparison", "delay"});
  const std::optional<double> new_delay = number_at(new_side.summary, {"comparison", "delay"});
  if (old_delay != new_delay)
    diff.delay =
        DelayDrift{old_delay, new_delay, !old_delay || !new_delay || std::abs(*new_delay - *old_delay) > tolerance};

  const auto old_claims = claims_by_id(old_side.summary);
  for (const auto& [id, c] : claims_by_id(new_side.summary)) {
    const auto it = old_claims.find(id);
    const std::string name = string_at(c, "controller") + " " + string_at(c, "class") + " for " +
                             fixed(number_at(c, {"from"}).value_or(0), 2) + " < Ω < " +
                             fixed(number_at(c, {"to"}).value_or(0), 2);
    if (it == old_claims.end()) {
      diff.notes.push_back("claim " + name + " is only in NEW");
      continue;
    }
    const std::string a = string_at(it->second, "verdict"), b = string_at(c, "verdict");
    if (a != b) diff.verdicts.push_back({id, name, a, b});
  }

  for (const ReportSide* s : {&old_side, &new_side})
    if (!s->has_sweeps)
      diff.notes.push_back((s == &old_side ? "OLD (" : "NEW (") + s->path.string() +
                           ") has no sweep tables (a bare summary.json or no data/*-sweep-*.csv): classes and section "
                           "points not compared");
  if (old_side.has_sweeps && new_side.has_sweeps)
    for (const SweepTable& t : new_side.sweeps)
      if (const SweepTable* o = find_sweep(old_side, t.controller, t.direction)) compare_sweeps(*o, t, tolerance, diff);
  return diff;
}

std::string diff_markdown(const ReportDiff& d) {
  std::string md = "## whirl diff: `" + markdown_cell(d.old_name) + "` → `" + markdown_cell(d.new_name) + "`\n\n";
  const std::string tol = fixed(d.tolerance, 4);
  if (d.beyond_tolerance()) {
    md += "**❌ Drift beyond the tolerance " + tol + ":**";
    for (const OnsetDrift& o : d.onsets)
      if (o.beyond)
        md += " " + o.label + " onset (" + to_string(o.direction) + ") " + onset_text(o.old_onset) + " → " +
              onset_text(o.new_onset) +
              (o.old_onset && o.new_onset ? " (" + signed_fixed(*o.new_onset - *o.old_onset, 4) + ")" : "") + ";";
    if (d.delay && d.delay->beyond)
      md += " onset delay " + onset_text(d.delay->old_delay) + " → " + onset_text(d.delay->new_delay) + ";";
    for (const PointDrift& p : d.points)
      if (p.beyond)
        md += " " + p.controller + " " + p.response_class.label() + " section points moved by " + fixed(p.distance, 4) +
              " at Ω = " + fixed(p.omega, 4) + ";";
    md.back() = '.';
    md += "\n";
  } else if (d.empty()) {
    md += "**✅ No differences** (tolerance " + tol + "): the same onsets, delay, verdicts" +
          (d.compared_speeds > 0
               ? ", classes and section points at " + std::to_string(d.compared_speeds) + " compared speeds"
               : std::string()) +
          ".\n";
  } else {
    md += "**✅ Within the tolerance " + tol + "**, with the differences below.\n";
  }
  if (!d.onsets.empty()) {
    md += "\n### Onsets\n\n| controller | direction | old | new | drift | |\n|---|---|---|---|---|---|\n";
    for (const OnsetDrift& o : d.onsets)
      md += "| " + markdown_cell(o.label) + " | " + to_string(o.direction) + " | " + onset_text(o.old_onset) + " | " +
            onset_text(o.new_onset) + " | " +
            (o.old_onset && o.new_onset ? signed_fixed(*o.new_onset - *o.old_onset, 4) : std::string("—")) + " | " +
            (o.beyond ? "❌ beyond " : "within ") + tol + " |\n";
  }
  if (d.delay)
    md += "\n### Onset delay\n\n" + onset_text(d.delay->old_delay) + " → " + onset_text(d.delay->new_delay) +
          (d.delay->old_delay && d.delay->new_delay
               ? " (" + signed_fixed(*d.delay->new_delay - *d.delay->old_delay, 4) + ")"
               : std::string()) +
          (d.delay->beyond ? ", ❌ beyond " : ", within ") + tol + ".\n";
  if (!d.verdicts.empty()) {
    md += "\n### Claims whose verdict changed\n\n| claim | old | new |\n|---|---|---|\n";
    for (const VerdictChange& v : d.verdicts)
      md += "| " + markdown_cell(v.name) + " | " + v.old_verdict + " | " + v.new_verdict + " |\n";
  }
  if (!d.classes.empty()) {
    md +=
        "\n### Speeds whose class changed\n\n| controller | direction | Ω | speeds | old | new "
        "|\n|---|---|---|---|---|---|\n";
    for (const ClassChange& c : d.classes)
      md += "| " + c.controller + " | " + to_string(c.direction) + " | " +
            (c.speeds > 1 ? fixed(c.from, 4) + "–" + fixed(c.to, 4) : fixed(c.from, 4)) + " | " +
            std::to_string(c.speeds) + " | " + c.old_class.label() + " | " + c.new_class.label() + " |\n";
  }
  if (!d.points.empty()) {
    md +=
        "\n### Largest section-point drift among speeds of equal class\n\n"
        "| controller | direction | Ω | class | drift | |\n|---|---|---|---|---|---|\n";
    for (const PointDrift& p : d.points)
      md += "| " + p.controller + " | " + to_string(p.direction) + " | " + fixed(p.omega, 4) + " | " +
            p.response_class.label() + " | " + fixed(p.distance, 6) + " | " +
            (p.periodic ? (p.beyond ? "❌ beyond " : "within ") + tol
                        : std::string("not gated (a non-periodic attractor is sampled, not fixed)")) +
            " |\n";
  }
  if (!d.notes.empty()) {
    md += "\n";
    for (const std::string& n : d.notes) md += "- " + markdown_cell(n) + "\n";
  }
  return md;
}

nlohmann::json diff_json(const ReportDiff& d) {
  const auto number = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); };
  nlohmann::json onsets = nlohmann::json::array(), verdicts = nlohmann::json::array(),
                 classes = nlohmann::json::array(), points = nlohmann::json::array();
  for (const OnsetDrift& o : d.onsets)
    onsets.push_back(
        {{"controller", o.controller},
         {"direction", to_string(o.direction)},
         {"old", number(o.old_onset)},
         {"new", number(o.new_onset)},
         {"drift", o.old_onset && o.new_onset ? nlohmann::json(*o.new_onset - *o.old_onset) : nlohmann::json()},
         {"beyond_tolerance", o.beyond}});
  for (const VerdictChange& v : d.verdicts)
    verdicts.push_back({{"id", v.id}, {"claim", v.name}, {"old", v.old_verdict}, {"new", v.new_verdict}});
  for (const ClassChange& c : d.classes)
    classes.push_back({{"controller", c.controller},
                       {"direction", to_string(c.direction)},
                       {"from", c.from},
                       {"to", c.to},
                       {"speeds", c.speeds},
                       {"old", c.old_class.label()},
                       {"new", c.new_class.label()}});
  for (const PointDrift& p : d.points)
    points.push_back({{"controller", p.controller},
                      {"direction", to_string(p.direction)},
                      {"omega", p.omega},
                      {"class", p.response_class.label()},
                      {"distance", p.distance},
                      {"periodic", p.periodic},
                      {"beyond_tolerance", p.beyond}});
  nlohmann::json delay = nullptr;
  if (d.delay)
    delay = {
        {"old", number(d.delay->old_delay)},
        {"new", number(d.delay->new_delay)},
        {"drift", d.delay->old_delay && d.delay->new_delay ? nlohmann::json(*d.delay->new_delay - *d.delay->old_delay)
                                                           : nlohmann::json()},
        {"beyond_tolerance", d.delay->beyond}};
  return {{"old", d.old_name},
          {"new", d.new_name},
          {"tolerance", d.tolerance},
          {"beyond_tolerance", d.beyond_tolerance()},
          {"empty", d.empty()},
          {"onsets", onsets},
          {"delay", delay},
          {"verdicts", verdicts},
          {"classes", classes},
          {"section_points", points},
          {"compared_speeds", d.compared_speeds},
          {"notes", d.notes}};
}

}  // namespace whirl
