#include "output/report_diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "base/number_text.hpp"
#include "report/status.hpp"
#include "study/study.hpp"
#include "study/study_error.hpp"

namespace whirl {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const json& at_path(const json& j, std::initializer_list<const char*> path) {
  static const json null_value;
  const json* at = &j;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return null_value;
    at = &(*at)[key];
  }
  return *at;
}

std::optional<double> number_at(const json& j, std::initializer_list<const char*> path) {
  const json& at = at_path(j, path);
  return at.is_number() ? std::optional<double>(at.get<double>()) : std::nullopt;
}

std::string string_at(const json& j, const char* key, const std::string& fallback = "") {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : fallback;
}

const json& array_at(const json& j, std::initializer_list<const char*> path) {
  static const json empty = json::array();
  const json& at = at_path(j, path);
  return at.is_array() ? at : empty;
}

const json& object_at(const json& j, std::initializer_list<const char*> path) {
  static const json empty = json::object();
  const json& at = at_path(j, path);
  return at.is_object() ? at : empty;
}

std::string omega_text(const std::optional<double>& v) { return v ? fixed(*v, 4) : "none"; }

json number_json(const std::optional<double>& v) { return v ? json(*v) : json(); }

// The claims' rule (report/status.hpp): a drift equal to the tolerance, to its last binary digits, is within it.
bool beyond(double drift, double tolerance) { return !within_tolerance(drift, tolerance); }

// A value in a table cell: numbers to 4 decimals (integers as they are), a band {from, to, …} as its range,
// a list item by item, text as it is.
std::string value_text(const json& v) {
  if (v.is_null()) return "none";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) return fixed(v.get<double>(), 4);
  if (v.is_string()) return v.get<std::string>();
  if (v.is_object() && v.contains("from") && v.contains("to") && v["from"].is_number() && v["to"].is_number()) {
    std::string text = fixed(v["from"].get<double>(), 4) + "–" + fixed(v["to"].get<double>(), 4);
    std::string rest;
    for (const auto& [key, value] : v.items())
      if (key != "from" && key != "to") rest += (rest.empty() ? "" : ", ") + key + " " + value_text(value);
    return rest.empty() ? text : text + " (" + rest + ")";
  }
  if (v.is_array()) {
    if (v.empty()) return "none";
    std::string text;
    for (const json& item : v) text += (text.empty() ? "" : "; ") + value_text(item);
    return text;
  }
  if (v.is_object()) {
    std::string text;
    for (const auto& [key, value] : v.items()) text += (text.empty() ? "" : ", ") + key + " " + value_text(value);
    return "{" + text + "}";
  }
  return v.dump();
}

bool is_integer(const json& v) { return v.is_number_integer() || v.is_number_unsigned(); }

struct LeafChange {
  std::string path;
  json old_value, new_value;
  std::optional<double> drift;
  bool beyond = false;
};

// Every leaf where two values differ, generically: integers, text, booleans and nulls exactly, other
// numbers within `tolerance`; objects by key (a key on one side only is a change), arrays by index when they
// have the same length, else as a whole. So a field added to a band later is compared without new code.
void compare_leaves(const std::string& path, const json& a, const json& b, double tolerance,
                    std::vector<LeafChange>& out) {
  if (a.is_number() && b.is_number() && !(is_integer(a) && is_integer(b))) {
    const double drift = b.get<double>() - a.get<double>();
    if (drift != 0.0) out.push_back({path, a, b, drift, beyond(drift, tolerance)});
    return;
  }
  if (a.is_object() && b.is_object()) {
    std::set<std::string> keys;
    for (const auto& [key, value] : a.items()) keys.insert(key);
    for (const auto& [key, value] : b.items()) keys.insert(key);
    for (const std::string& key : keys) {
      const std::string at = path.empty() ? key : path + "." + key;
      if (!a.contains(key) || !b.contains(key))
        out.push_back({at, a.contains(key) ? a[key] : json(), b.contains(key) ? b[key] : json(), std::nullopt, true});
      else
        compare_leaves(at, a[key], b[key], tolerance, out);
    }
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      compare_leaves(path + "[" + std::to_string(i + 1) + "]", a[i], b[i], tolerance, out);
    return;
  }
  if (a != b) out.push_back({path, a, b, std::nullopt, true});
}

std::string verdict_cell(bool is_beyond, const std::string& tolerance) {
  return is_beyond ? "❌ changed" : "within " + tolerance;
}

// The controller as the reports label it (NEW's label, else OLD's, else its name).
struct Labels {
  const json& old_summary;
  const json& new_summary;
  std::string operator()(const std::string& name) const {
    for (const json* s : {&new_summary, &old_summary}) {
      const json& controllers = object_at(*s, {"controllers"});
      const auto it = controllers.find(name);
      if (it != controllers.end() && !string_at(*it, "label").empty()) return string_at(*it, "label");
    }
    return name;
  }
};

std::set<std::string> key_union(const json& a, const json& b) {
  std::set<std::string> keys;
  for (const json* j : {&a, &b})
    if (j->is_object())
      for (const auto& [key, value] : j->items()) keys.insert(key);
  return keys;
}

std::string side_only(const json& a, const json& b) {
  return a.is_null() ? "only in NEW" : b.is_null() ? "only in OLD" : "";
}

}  // namespace

namespace {

DiffKind make_kind(std::string id, std::string compared, std::vector<std::string> columns) {
  DiffKind k;
  k.id = std::move(id);
  k.compared = std::move(compared);
  k.columns = std::move(columns);
  return k;
}

const SweepTable* find_sweep(const ReportSide& side, const std::string& controller, Direction direction) {
  for (const SweepTable& t : side.sweeps)
    if (t.controller == controller && t.direction == direction) return &t;
  return nullptr;
}

// The largest distance from a point of `from` to its nearest point of `to`, in about linear time: `to`
// (duplicates dropped) is bucketed into a square grid of about one point a cell, and each point of `from`
// searches rings of cells outward until no nearer point can remain, or until it cannot raise the answer.
double directed_hausdorff(const std::vector<std::array<double, 2>>& from, std::vector<std::array<double, 2>> to) {
  if (from.empty() || to.empty()) return 0.0;
  std::sort(to.begin(), to.end());
  to.erase(std::unique(to.begin(), to.end()), to.end());
  double lo_x = to[0][0], hi_x = lo_x, lo_y = to[0][1], hi_y = lo_y;
  for (const auto& q : to)
    lo_x = std::min(lo_x, q[0]), hi_x = std::max(hi_x, q[0]), lo_y = std::min(lo_y, q[1]), hi_y = std::max(hi_y, q[1]);
  const long side = std::max(1L, static_cast<long>(std::ceil(std::sqrt(static_cast<double>(to.size())))));
  const double cell = std::max(hi_x - lo_x, hi_y - lo_y) / static_cast<double>(side);
  const auto index = [&](double v, double lo) {
    if (!(cell > 0.0)) return 0L;
    return std::clamp(static_cast<long>(std::floor((v - lo) / cell)), 0L, side - 1);
  };
  std::vector<std::vector<std::size_t>> cells(static_cast<std::size_t>(side * side));
  for (std::size_t i = 0; i < to.size(); ++i)
    cells[static_cast<std::size_t>(index(to[i][1], lo_y) * side + index(to[i][0], lo_x))].push_back(i);
  double worst = 0.0;
  for (const auto& p : from) {
    const long cx = index(p[0], lo_x), cy = index(p[1], lo_y);
    double best = std::numeric_limits<double>::infinity();
    for (long r = 0; r < side; ++r) {
      for (long y = std::max(0L, cy - r); y <= std::min(side - 1, cy + r); ++y)
        for (long x = std::max(0L, cx - r); x <= std::min(side - 1, cx + r); ++x) {
          if (std::max(std::abs(x - cx), std::abs(y - cy)) != r) continue;  // only the ring's cells
          for (std::size_t i : cells[static_cast<std::size_t>(y * side + x)])
            best = std::min(best, std::hypot(p[0] - to[i][0], p[1] - to[i][1]));
        }
      // Cells beyond ring r are at least r cells away; and p cannot raise the answer once best ≤ worst.
      if (best <= worst || best <= static_cast<double>(r) * cell) break;
    }
    worst = std::max(worst, best);
  }
  return worst;
}

double hausdorff(const std::vector<std::array<double, 2>>& a, const std::vector<std::array<double, 2>>& b) {
  return std::max(directed_hausdorff(a, b), directed_hausdorff(b, a));
}

// What the diff holds while it is built: the two sides, the tolerance and its text, the labels.
struct Context {
  const ReportSide& old_side;
  const ReportSide& new_side;
  double tolerance;
  std::string tol;  // the tolerance as printed
  Labels label;
  const json& a() const { return old_side.summary; }
  const json& b() const { return new_side.summary; }
};

DiffKind onsets_kind(const Context& x) {
  DiffKind k =
      make_kind("onsets", "per controller and direction, within " + x.tol + " in Ω (appearing or vanishing: changed)",
                {"controller", "direction", "old", "new", "drift", ""});
  const json& a = object_at(x.a(), {"controllers"});
  const json& b = object_at(x.b(), {"controllers"});
  for (const std::string& name : key_union(a, b)) {
    if (!a.contains(name) || !b.contains(name)) {
      const std::string where = a.contains(name) ? "only in OLD" : "only in NEW";
      k.rows.push_back({{x.label(name), "—", a.contains(name) ? "controller" : "—",
                         b.contains(name) ? "controller" : "—", "—", "❌ " + where},
                        {{"controller", name}, {"label", x.label(name)}, {"only_in", a.contains(name) ? "OLD" : "NEW"}},
                        true});
      continue;
    }
    for (const char* direction : {"up", "down"}) {
      const std::optional<double> o = number_at(a[name], {"onset", direction}),
                                  n = number_at(b[name], {"onset", direction});
      if (o == n) continue;
      const bool out = !o || !n || beyond(*n - *o, x.tolerance);
      const json drift = o && n ? json(*n - *o) : json();
      k.rows.push_back({{x.label(name), direction, omega_text(o), omega_text(n),
                         o && n ? signed_fixed(*n - *o, 4) : "—", verdict_cell(out, x.tol)},
                        {{"controller", name},
                         {"label", x.label(name)},
                         {"direction", direction},
                         {"old", number_json(o)},
                         {"new", number_json(n)},
                         {"drift", drift},
                         {"beyond_tolerance", out}},
                        out});
    }
  }
  return k;
}

DiffKind delay_kind(const Context& x) {
  DiffKind k = make_kind("delay", "the onset delay, within " + x.tol + " in Ω", {"old", "new", "drift", ""});
  const std::optional<double> o = number_at(x.a(), {"comparison", "delay"}),
                              n = number_at(x.b(), {"comparison", "delay"});
  if (o != n) {
    const bool out = !o || !n || beyond(*n - *o, x.tolerance);
    const json drift = o && n ? json(*n - *o) : json();
    k.rows.push_back({{omega_text(o), omega_text(n), o && n ? signed_fixed(*n - *o, 4) : "—", verdict_cell(out, x.tol)},
                      {{"old", number_json(o)}, {"new", number_json(n)}, {"drift", drift}, {"beyond_tolerance", out}},
                      out});
  }
  return k;
}

// summary.json's `envelope`: per controller, its bands per direction and regime, and its hysteresis bands.
DiffKind envelope_kind(const Context& x) {
  DiffKind k =
      make_kind("envelope",
                "bands per controller, direction and regime, and hysteresis bands: edges and other numbers within " +
                    x.tol + ", counts, classes and text exactly",
                {"controller", "where", "old", "new", "drift", ""});
  const json& a = object_at(x.a(), {"envelope"});
  const json& b = object_at(x.b(), {"envelope"});
  for (const std::string& name : key_union(a, b)) {
    std::vector<LeafChange> changes;
    compare_leaves("", a.contains(name) ? a[name] : json(), b.contains(name) ? b[name] : json(), x.tolerance, changes);
    for (LeafChange& c : changes) {
      // "directions.up.struck-stator[1].to" → "up, struck-stator band 1, to"
      std::string where;
      for (const char ch : c.path.rfind("directions.", 0) == 0 ? c.path.substr(11) : c.path)
        where += ch == '.'   ? std::string(", ")
                 : ch == '[' ? std::string(" band ")
                 : ch == ']' ? std::string()
                             : std::string(1, ch);
      if (where.empty()) where = side_only(c.old_value, c.new_value);
      k.rows.push_back({{x.label(name), where, value_text(c.old_value), value_text(c.new_value),
                         c.drift ? signed_fixed(*c.drift, 4) : "—", verdict_cell(c.beyond, x.tol)},
                        {{"controller", name},
                         {"label", x.label(name)},
                         {"path", c.path},
                         {"old", c.old_value},
                         {"new", c.new_value},
                         {"drift", number_json(c.drift)},
                         {"beyond_tolerance", c.beyond}},
                        c.beyond});
    }
  }
  return k;
}

struct ClassBand {  // consecutive compared speeds with the same change of class
  double from = 0.0, to = 0.0;
  int speeds = 0;
  ResponseClass old_class, new_class;
};

// Per-speed classes and the section points of periodic responses, for one sweep both sides have.
void compare_sweeps(const Context& x, const SweepTable& old_table, const SweepTable& new_table, DiffKind& classes,
                    DiffKind& points, int& compared) {
  std::vector<const SweepSpeed*> a, b;
  for (const SweepSpeed& s : old_table.speeds) a.push_back(&s);
  for (const SweepSpeed& s : new_table.speeds) b.push_back(&s);
  const auto by_omega = [](const SweepSpeed* p, const SweepSpeed* q) { return p->omega < q->omega; };
  std::sort(a.begin(), a.end(), by_omega);
  std::sort(b.begin(), b.end(), by_omega);
  const std::string label = x.label(new_table.controller);
  const char* direction = to_string(new_table.direction);
  std::vector<ClassBand> bands;
  std::optional<ClassBand> open;
  struct Worst {
    double distance = 0.0, omega = 0.0;
    ResponseClass cls;
  };
  std::optional<Worst> periodic, other;
  int only_old = 0, only_new = 0;
  const auto close = [&] {
    if (open) bands.push_back(*open);
    open.reset();
  };
  for (std::size_t i = 0, j = 0; i < a.size() || j < b.size();) {
    if (j == b.size() || (i < a.size() && a[i]->omega < b[j]->omega - 1e-9)) {
      ++only_old, ++i;
      continue;
    }
    if (i == a.size() || b[j]->omega < a[i]->omega - 1e-9) {
      ++only_new, ++j;
      continue;
    }
    const SweepSpeed& o = *a[i++];
    const SweepSpeed& n = *b[j++];
    ++compared;
    if (o.response_class != n.response_class) {
      if (open && open->old_class == o.response_class && open->new_class == n.response_class) {
        open->to = n.omega;
        ++open->speeds;
      } else {
        close();
        open = ClassBand{n.omega, n.omega, 1, o.response_class, n.response_class};
      }
      continue;
    }
    close();
    if (o.points.empty() || n.points.empty()) continue;
    const double d = hausdorff(o.points, n.points);
    std::optional<Worst>& worst = n.response_class.kind == ResponseKind::periodic ? periodic : other;
    if (d > 0.0 && (!worst || d > worst->distance)) worst = Worst{d, n.omega, n.response_class};
  }
  close();
  for (const ClassBand& c : bands)
    classes.rows.push_back(
        {{label, direction, c.speeds > 1 ? fixed(c.from, 4) + "–" + fixed(c.to, 4) : fixed(c.from, 4),
          std::to_string(c.speeds), c.old_class.label(), c.new_class.label()},
         {{"controller", new_table.controller},
          {"label", label},
          {"direction", direction},
          {"from", c.from},
          {"to", c.to},
          {"speeds", c.speeds},
          {"old", c.old_class.label()},
          {"new", c.new_class.label()}},
         true});
  if (only_old + only_new > 0)
    classes.rows.push_back(
        {{label, direction, "—", std::to_string(only_old + only_new), std::to_string(only_old) + " speeds only in OLD",
          std::to_string(only_new) + " only in NEW"},
         {{"controller", new_table.controller},
          {"label", label},
          {"direction", direction},
          {"only_in_old", only_old},
          {"only_in_new", only_new}},
         true});
  for (const auto& [w, is_periodic] : {std::pair{periodic, true}, std::pair{other, false}}) {
    if (!w) continue;
    const bool out = is_periodic && beyond(w->distance, x.tolerance);
    points.rows.push_back(
        {{label, direction, fixed(w->omega, 4), w->cls.label(), fixed(w->distance, 6),
          is_periodic ? verdict_cell(out, x.tol) : "not gated (a non-periodic attractor is sampled, not fixed)"},
         {{"controller", new_table.controller},
          {"label", label},
          {"direction", direction},
          {"omega", w->omega},
          {"class", w->cls.label()},
          {"distance", w->distance},
          {"periodic", is_periodic},
          {"beyond_tolerance", out}},
         out});
  }
}

std::string no_sweeps_note(const Context& x) {
  std::string note;
  for (const ReportSide* s : {&x.old_side, &x.new_side})
    if (!s->has_sweeps)
      note += std::string(note.empty() ? "" : "; ") + (s == &x.old_side ? "OLD (" : "NEW (") + s->path.string() +
              ") has no sweep tables (a bare summary.json, or no data/*-sweep-*.csv)";
  return note;
}

void sweep_kinds(const Context& x, DiffKind& classes, DiffKind& points, int& compared) {
  classes = make_kind("classes",
                      "class and period of every speed of every sweep direction, exactly (changed speeds as bands)",
                      {"controller", "direction", "Ω", "speeds", "old", "new"});
  points = make_kind("section-points",
                     "the largest drift of a periodic response's section points among speeds of equal class, within " +
                         x.tol + " in units of g0",
                     {"controller", "direction", "Ω", "class", "drift", ""});
  if (!x.old_side.has_sweeps || !x.new_side.has_sweeps) {
    classes.compared_at_all = points.compared_at_all = false;
    classes.note = points.note = no_sweeps_note(x);
    return;
  }
  for (const ReportSide* s : {&x.old_side, &x.new_side}) {
    const ReportSide* other = s == &x.old_side ? &x.new_side : &x.old_side;
    for (const SweepTable& t : s->sweeps)
      if (!find_sweep(*other, t.controller, t.direction))
        classes.rows.push_back({{x.label(t.controller), to_string(t.direction), "—", std::to_string(t.speeds.size()),
                                 s == &x.old_side ? "sweep" : "—", s == &x.old_side ? "—" : "sweep"},
                                {{"controller", t.controller},
                                 {"label", x.label(t.controller)},
                                 {"direction", to_string(t.direction)},
                                 {"only_in", s == &x.old_side ? "OLD" : "NEW"}},
                                true});
  }
  for (const SweepTable& t : x.new_side.sweeps)
    if (const SweepTable* o = find_sweep(x.old_side, t.controller, t.direction))
      compare_sweeps(x, *o, t, classes, points, compared);
}

std::map<std::string, const json*> by_key(const json& list, const char* key) {
  std::map<std::string, const json*> out;
  if (list.is_array())
    for (const json& item : list) out[string_at(item, key)] = &item;
  return out;
}

// summary.json's status.checks by their stable id.
DiffKind claims_kind(const Context& x) {
  DiffKind k =
      make_kind("claims", "each check's status (pass, fail, expected-fail, unexpected-pass, not-compared), exactly",
                {"check", "id", "old", "new"});
  const auto a = by_key(array_at(x.a(), {"status", "checks"}), "id");
  const auto b = by_key(array_at(x.b(), {"status", "checks"}), "id");
  std::set<std::string> ids;
  for (const auto* m : {&a, &b})
    for (const auto& [id, c] : *m) ids.insert(id);
  for (const std::string& id : ids) {
    const json none;
    const json& o = a.count(id) ? *a.at(id) : none;
    const json& n = b.count(id) ? *b.at(id) : none;
    const std::string old_status = o.is_null() ? "—" : string_at(o, "status");
    const std::string new_status = n.is_null() ? "—" : string_at(n, "status");
    if (old_status == new_status) continue;
    const std::string name = string_at(n, "name", string_at(o, "name", id));
    k.rows.push_back({{name, id, old_status, new_status},
                      {{"id", id}, {"check", name}, {"old", old_status}, {"new", new_status}},
                      true});
  }
  return k;
}

// summary.json's maps: each map's onset curve (per direction, the onset at each map value).
DiffKind maps_kind(const Context& x) {
  DiffKind k = make_kind("maps", "each map's onset curve per direction and map value, within " + x.tol + " in Ω",
                         {"map", "direction", "value", "old", "new", "drift", ""});
  // Keyed by controller and key; shown with the controller's label ("TVS controller.tvs.P2").
  const auto map_id = [](const json& m) { return string_at(m, "controller") + " " + string_at(m, "key"); };
  const auto shown = [&](const std::string& id) {
    const std::size_t space = id.find(' ');
    return x.label(id.substr(0, space)) + id.substr(space);
  };
  std::map<std::string, const json*> a, b;
  for (const json& m : array_at(x.a(), {"maps"})) a[map_id(m)] = &m;
  for (const json& m : array_at(x.b(), {"maps"})) b[map_id(m)] = &m;
  std::set<std::string> ids;
  for (const auto* m : {&a, &b})
    for (const auto& [id, v] : *m) ids.insert(id);
  for (const std::string& id : ids) {
    if (!a.count(id) || !b.count(id)) {
      k.rows.push_back({{shown(id), "—", "—", a.count(id) ? "map" : "—", b.count(id) ? "map" : "—", "—", "❌ changed"},
                        {{"map", id}, {"only_in", a.count(id) ? "OLD" : "NEW"}},
                        true});
      continue;
    }
    const json& oa = object_at(*a.at(id), {"onset"});
    const json& ob = object_at(*b.at(id), {"onset"});
    for (const std::string& direction : key_union(oa, ob)) {
      const auto curve = [&](const json& onset) {
        std::vector<std::pair<double, std::optional<double>>> points;
        if (onset.contains(direction) && onset[direction].is_array())
          for (const json& p : onset[direction])
            points.push_back({number_at(p, {"value"}).value_or(0.0), number_at(p, {"onset", "omega"})});
        return points;
      };
      const auto ca = curve(oa), cb = curve(ob);
      std::vector<std::pair<double, std::pair<std::optional<double>, std::optional<double>>>> pairs;
      std::set<std::size_t> used;
      for (const auto& [value, onset] : ca) {
        std::optional<double> other;
        bool found = false;
        for (std::size_t i = 0; i < cb.size(); ++i)
          if (!used.count(i) && std::abs(cb[i].first - value) <= 1e-12 * std::max(1.0, std::abs(value))) {
            other = cb[i].second, found = true, used.insert(i);
            break;
          }
        if (!found) {
          k.rows.push_back({{shown(id), direction, fixed(value, 4), omega_text(onset), "no such row", "—", "❌ changed"},
                            {{"map", id}, {"direction", direction}, {"value", value}, {"only_in", "OLD"}},
                            true});
          continue;
        }
        if (onset == other) continue;
        const bool out = !onset || !other || beyond(*other - *onset, x.tolerance);
        const json drift = onset && other ? json(*other - *onset) : json();
        k.rows.push_back({{shown(id), direction, fixed(value, 4), omega_text(onset), omega_text(other),
                           onset && other ? signed_fixed(*other - *onset, 4) : "—", verdict_cell(out, x.tol)},
                          {{"map", id},
                           {"direction", direction},
                           {"value", value},
                           {"old", number_json(onset)},
                           {"new", number_json(other)},
                           {"drift", drift},
                           {"beyond_tolerance", out}},
                          out});
      }
      for (std::size_t i = 0; i < cb.size(); ++i)
        if (!used.count(i))
          k.rows.push_back(
              {{shown(id), direction, fixed(cb[i].first, 4), "no such row", omega_text(cb[i].second), "—", "❌ changed"},
               {{"map", id}, {"direction", direction}, {"value", cb[i].first}, {"only_in", "NEW"}},
               true});
    }
  }
  return k;
}

// Each detail speed: class and period exactly, Floquet multipliers and the largest radius within T.
DiffKind details_kind(const Context& x) {
  DiffKind k =
      make_kind("details",
                "each detail speed's class and period exactly, Floquet multipliers and largest radius within " + x.tol +
                    "; each controller's Mathieu verdict exactly, its largest multiplier within " + x.tol,
                {"controller", "Ω", "what", "old", "new", ""});
  const json& a = object_at(x.a(), {"controllers"});
  const json& b = object_at(x.b(), {"controllers"});
  std::set<std::string> missing_fields;
  for (const std::string& name : key_union(a, b)) {
    if (!a.contains(name) || !b.contains(name)) continue;  // the onsets row says so
    const auto speeds = [](const json& c) {
      std::map<double, const json*> out;
      for (const json& d : array_at(c, {"details"})) out[number_at(d, {"omega"}).value_or(0.0)] = &d;
      return out;
    };
    const auto da = speeds(a[name]), db = speeds(b[name]);
    std::set<double> omegas;
    for (const auto* m : {&da, &db})
      for (const auto& [omega, d] : *m) omegas.insert(omega);
    for (const double omega : omegas) {
      const auto row = [&](const std::string& what, const std::string& o, const std::string& n, bool out,
                           const json& extra = json::object()) {
        json j = {{"controller", name}, {"label", x.label(name)}, {"omega", omega}, {"what", what}, {"old", o},
                  {"new", n},           {"beyond_tolerance", out}};
        j.update(extra);
        k.rows.push_back({{x.label(name), fixed(omega, 4), what, o, n, verdict_cell(out, x.tol)}, j, out});
      };
      if (!da.count(omega) || !db.count(omega)) {
        row("detail speed", da.count(omega) ? "present" : "—", db.count(omega) ? "present" : "—", true);
        continue;
      }
      const json& o = *da.at(omega);
      const json& n = *db.at(omega);
      if (string_at(o, "class") != string_at(n, "class"))
        row("class", string_at(o, "class"), string_at(n, "class"), true);
      for (const char* field : {"period", "multipliers", "max_radius"})
        if (!o.contains(field) || !n.contains(field))
          missing_fields.insert(std::string(field) + (o.contains(field) ? " (not in NEW)" : " (not in OLD)"));
      if (o.contains("period") && n.contains("period") && o["period"] != n["period"])
        row("period", value_text(o["period"]), value_text(n["period"]), true);
      if (o.contains("max_radius") && n.contains("max_radius") && o["max_radius"].is_number() &&
          n["max_radius"].is_number()) {
        const double drift = n["max_radius"].get<double>() - o["max_radius"].get<double>();
        if (drift != 0.0)
          row("largest radius /g0", value_text(o["max_radius"]), value_text(n["max_radius"]),
              beyond(drift, x.tolerance), {{"drift", drift}});
      }
      if (o.contains("multipliers") && n.contains("multipliers")) {
        const json& ma = o["multipliers"];
        const json& mb = n["multipliers"];
        const auto text = [](const json& list) {
          std::string t;
          for (const json& m : list)
            if (m.is_array() && m.size() == 2)
              t += (t.empty() ? "" : ", ") + fixed(m[0].get<double>(), 4) + signed_fixed(m[1].get<double>(), 4) + "i";
          return t.empty() ? std::string("none") : t;
        };
        double worst = 0.0;
        bool differ = ma.size() != mb.size();
        for (std::size_t i = 0; !differ && i < ma.size(); ++i)
          if (ma[i].is_array() && mb[i].is_array() && ma[i].size() == 2 && mb[i].size() == 2)
            worst = std::max(worst, std::hypot(mb[i][0].get<double>() - ma[i][0].get<double>(),
                                               mb[i][1].get<double>() - ma[i][1].get<double>()));
        if (differ || worst > 0.0)
          row("Floquet multipliers", text(ma), text(mb), differ || beyond(worst, x.tolerance), {{"drift", worst}});
      }
    }
    // The Mathieu verdict of the controller: stable exactly, the largest multiplier within T.
    const json& ma = object_at(a[name], {"mathieu"});
    const json& mb = object_at(b[name], {"mathieu"});
    const auto mathieu_row = [&](const std::string& what, const std::string& o, const std::string& n, bool out) {
      k.rows.push_back({{x.label(name), "—", what, o, n, verdict_cell(out, x.tol)},
                        {{"controller", name},
                         {"label", x.label(name)},
                         {"omega", nullptr},
                         {"what", what},
                         {"old", o},
                         {"new", n},
                         {"beyond_tolerance", out}},
                        out});
    };
    if (ma.contains("stable") != mb.contains("stable"))
      missing_fields.insert(std::string("mathieu") + (ma.contains("stable") ? " (not in NEW)" : " (not in OLD)"));
    if (ma.contains("stable") && mb.contains("stable") && ma["stable"] != mb["stable"])
      mathieu_row("Mathieu stable", value_text(ma["stable"]), value_text(mb["stable"]), true);
    const std::optional<double> oa = number_at(ma, {"max_multiplier"}), ob = number_at(mb, {"max_multiplier"});
    if (oa != ob)
      mathieu_row("Mathieu largest multiplier", oa ? value_text(*oa) : "—", ob ? value_text(*ob) : "—",
                  !oa || !ob || beyond(*ob - *oa, x.tolerance));
  }
  if (!missing_fields.empty()) {
    k.partial = true;
    std::string note = "not compared, an older summary.json:";
    for (const std::string& f : missing_fields) note += " " + f;
    k.note = note;
  }
  return k;
}

// summary.json's paper_figures: how each of the paper's figures is answered by ours, and the onset
// attribution the maps give (what moves the onset: the mean gain or the modulation).
DiffKind paper_figures_kind(const Context& x) {
  DiffKind k = make_kind(
      "paper-figures", "each paper figure's verdict and our class there, and the onset attribution's verdict, exactly",
      {"paper figure", "what", "old", "new"});
  const auto a = by_key(array_at(x.a(), {"paper_figures"}), "number");
  const auto b = by_key(array_at(x.b(), {"paper_figures"}), "number");
  std::set<std::string> numbers;
  for (const auto* m : {&a, &b})
    for (const auto& [number, f] : *m) numbers.insert(number);
  for (const std::string& number : numbers)
    for (const char* field : {"verdict", "our_class"}) {
      const std::string o = a.count(number) ? string_at(*a.at(number), field) : "—";
      const std::string n = b.count(number) ? string_at(*b.at(number), field) : "—";
      if (o != n)
        k.rows.push_back(
            {{"Fig. " + number, field, o, n}, {{"number", number}, {"what", field}, {"old", o}, {"new", n}}, true});
    }
  const std::string o = string_at(object_at(x.a(), {"onset_attribution"}), "verdict", "none");
  const std::string n = string_at(object_at(x.b(), {"onset_attribution"}), "verdict", "none");
  if (o != n)
    k.rows.push_back({{"onset attribution", "verdict", o, n},
                      {{"number", nullptr}, {"what", "onset_attribution"}, {"old", o}, {"new", n}},
                      true});
  return k;
}

DiffKind findings_kind(const Context& x) {
  DiffKind k = make_kind("findings", "each finding's status, exactly", {"finding", "old", "new"});
  const auto a = by_key(array_at(x.a(), {"findings"}), "id");
  const auto b = by_key(array_at(x.b(), {"findings"}), "id");
  std::set<std::string> ids;
  for (const auto* m : {&a, &b})
    for (const auto& [id, f] : *m) ids.insert(id);
  for (const std::string& id : ids) {
    const std::string o = a.count(id) ? string_at(*a.at(id), "status") : "—";
    const std::string n = b.count(id) ? string_at(*b.at(id), "status") : "—";
    if (o != n) k.rows.push_back({{id, o, n}, {{"id", id}, {"old", o}, {"new", n}}, true});
  }
  return k;
}

// What differs in the inputs: the study file's keys (both sides folders), the overrides, the parameters
// and sweep the summaries record, the numerics revision, whirl's version and the commit.
std::vector<InputChange> input_changes(const Context& x, std::vector<std::string>& notes) {
  std::vector<InputChange> out;
  std::set<std::string> keys_seen;
  if (x.old_side.study_text && x.new_side.study_text) {
    std::map<std::string, std::string> a, b;
    try {
      a = study_file_keys(*x.old_side.study_text, (x.old_side.path / "study.toml").string());
      b = study_file_keys(*x.new_side.study_text, (x.new_side.path / "study.toml").string());
    } catch (const StudyError& e) {
      notes.push_back(std::string("study keys not compared: ") + e.what());
    }
    std::set<std::string> keys;
    for (const auto* m : {&a, &b})
      for (const auto& [key, value] : *m) keys.insert(key);
    for (const std::string& key : keys) {
      const std::string o = a.count(key) ? a.at(key) : "—", n = b.count(key) ? b.at(key) : "—";
      if (o != n) out.push_back({"study key " + key, o, n}), keys_seen.insert(key);
    }
  } else {
    notes.push_back(
        "study keys not compared: only a report folder has its study.toml (the parameters and sweep "
        "summary.json records are)");
  }
  const auto overrides = [](const json& s) {
    std::string text;
    for (const json& o : array_at(s, {"study", "overrides"})) {
      if (!text.empty()) text += ' ';
      text += "--set ";
      text += o.is_string() ? o.get<std::string>() : o.dump();
    }
    return text.empty() ? std::string("none") : text;
  };
  if (overrides(x.a()) != overrides(x.b())) out.push_back({"overrides", overrides(x.a()), overrides(x.b())});
  for (const char* key : {"name", "file"}) {
    const std::string o = string_at(object_at(x.a(), {"study"}), key), n = string_at(object_at(x.b(), {"study"}), key);
    if (o != n) out.push_back({std::string("study ") + key, o, n});
  }
  const auto parameters = [](const json& s) {
    std::map<std::string, std::string> values;
    for (const json& p : array_at(s, {"parameters"})) values[string_at(p, "key")] = string_at(p, "value");
    return values;
  };
  const auto pa = parameters(x.a()), pb = parameters(x.b());
  std::set<std::string> pkeys;
  for (const auto* m : {&pa, &pb})
    for (const auto& [key, value] : *m) pkeys.insert(key);
  for (const std::string& key : pkeys) {
    const std::string o = pa.count(key) ? pa.at(key) : "—", n = pb.count(key) ? pb.at(key) : "—";
    if (o != n && !keys_seen.count(key)) out.push_back({"parameter " + key, o, n});
  }
  const json& sa = object_at(x.a(), {"sweep"});
  const json& sb = object_at(x.b(), {"sweep"});
  for (const std::string& key : key_union(sa, sb)) {
    const json none;
    const json& o = sa.contains(key) ? sa[key] : none;
    const json& n = sb.contains(key) ? sb[key] : none;
    if (o != n && !keys_seen.count("sweep." + key)) out.push_back({"sweep." + key, value_text(o), value_text(n)});
  }
  const auto provenance = [](const json& s, const char* key) {
    const json& v = at_path(s, {"provenance", key});
    return v.is_null() ? std::string("not recorded") : value_text(v);
  };
  for (const auto& [key, what] : {std::pair{"numerics_revision", "numerics revision"},
                                  std::pair{"version", "whirl version"}, std::pair{"commit", "commit"}})
    if (provenance(x.a(), key) != provenance(x.b(), key))
      out.push_back({what, provenance(x.a(), key), provenance(x.b(), key)});
  return out;
}

}  // namespace

const char* to_string(DiffState state) {
  switch (state) {
    case DiffState::same: return "no change";
    case DiffState::within: return "within tolerance";
    case DiffState::changed: return "changed";
    case DiffState::not_compared: return "not compared";
  }
  return "not compared";
}

int DiffKind::changes() const {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const DiffRow& r) { return r.beyond; }));
}

DiffState DiffKind::state() const {
  if (!compared_at_all) return DiffState::not_compared;
  if (changes() > 0) return DiffState::changed;
  return rows.empty() ? DiffState::same : DiffState::within;
}

const std::vector<std::string>& diff_kind_ids() {
  static const std::vector<std::string> ids{"onsets", "delay", "envelope", "classes",       "section-points",
                                            "claims", "maps",  "details",  "paper-figures", "findings"};
  return ids;
}

bool ReportDiff::changed() const { return !changed_kinds().empty(); }

std::vector<std::string> ReportDiff::uncompared() const {
  std::vector<std::string> out;
  for (const DiffKind& k : kinds)
    if (k.state() == DiffState::not_compared || k.partial) out.push_back(k.id);
  return out;
}

std::vector<std::string> ReportDiff::changed_kinds() const {
  std::vector<std::string> out;
  for (const DiffKind& k : kinds)
    if (k.state() == DiffState::changed) out.push_back(k.id);
  return out;
}

const DiffKind* ReportDiff::kind(const std::string& id) const {
  for (const DiffKind& k : kinds)
    if (k.id == id) return &k;
  return nullptr;
}

double section_point_distance(const std::vector<std::array<double, 2>>& a,
                              const std::vector<std::array<double, 2>>& b) {
  return hausdorff(a, b);
}

double default_tolerance(const ReportSide& old_side) {
  if (auto t = number_at(old_side.summary, {"status", "onset_tolerance"}); t && *t > 0.0) return *t;
  return 0.01;
}

ReportDiff diff_reports(const ReportSide& old_side, const ReportSide& new_side, double tolerance,
                        const std::string& tolerance_from) {
  ReportDiff diff;
  diff.old_name = old_side.path.string();
  diff.new_name = new_side.path.string();
  diff.tolerance = tolerance;
  diff.tolerance_from = tolerance_from;
  const Context x{old_side, new_side, tolerance, fixed(tolerance, 4), Labels{old_side.summary, new_side.summary}};
  diff.inputs = input_changes(x, diff.notes);
  DiffKind classes, points;
  sweep_kinds(x, classes, points, diff.compared_speeds);
  diff.kinds = {onsets_kind(x), delay_kind(x), envelope_kind(x), std::move(classes),    std::move(points),
                claims_kind(x), maps_kind(x),  details_kind(x),  paper_figures_kind(x), findings_kind(x)};
  return diff;
}

}  // namespace whirl
