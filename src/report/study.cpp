#include "report/study.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>

#include "figure/naming.hpp"

namespace whirl {

StudyError::StudyError(std::string where, std::string key, const std::string& message)
    : std::runtime_error(where + ": " + message), where_(std::move(where)), key_(std::move(key)) {}

namespace {

constexpr std::string_view override_prefix = "--set ";
// Stated maxima of the counts: far beyond any useful study, well short of what exhausts memory or time.
constexpr int max_periods = 1000000;       // transient periods
constexpr int max_points = 100000;         // section points per speed
constexpr int max_sweep_speeds = 100000;   // sweep.count
constexpr std::size_t max_controller_name = 64;

void check_toml_shape(const std::string& text, const std::string& file);
constexpr double inf = std::numeric_limits<double>::infinity();

// Shortest text that reads back as the same double ("0.001", "1e-10", "2").
std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? std::string(separator) : "") + items[i];
  return out;
}

// A node as the user wrote it, compactly: 0, 0.0, "abc", [0.1, 0], true, a table.
std::string format_node(const toml::node& n) {
  if (auto s = n.as_string()) return quote(s->get());
  if (auto i = n.as_integer()) return std::to_string(i->get());
  if (auto f = n.as_floating_point()) {
    std::string text = format_number(f->get());
    // Keep a float looking like one, so "must be an integer (got 20.0)" makes sense.
    if (text.find_first_of(".en") == std::string::npos) text += ".0";
    return text;
  }
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = n.as_array()) {
    std::vector<std::string> items;
    for (const auto& item : *a) items.push_back(format_node(item));
    return "[" + join(items, ", ") + "]";
  }
  if (n.is_table()) return "a table";
  std::ostringstream out;
  n.visit([&](const auto& v) {
    if constexpr (toml::is_date<decltype(v)> || toml::is_time<decltype(v)> || toml::is_date_time<decltype(v)>) out << v;
  });
  return out.str();
}

bool has_position(const toml::source_region& r) { return r.path && r.begin.line > 0; }

// The node itself if it has a source position, else its first descendant that has one (tables that an
// override created have none).
const toml::node* sourced(const toml::node* n) {
  if (!n) return nullptr;
  if (has_position(n->source())) return n;
  if (auto t = n->as_table())
    for (const auto& [k, v] : *t)
      if (auto s = sourced(&v)) return s;
  if (auto a = n->as_array())
    for (const auto& v : *a)
      if (auto s = sourced(&v)) return s;
  return nullptr;
}

bool from_override(const toml::source_region& r) { return r.path && r.path->starts_with(override_prefix); }

std::string where(const toml::source_region& r, const std::string& file) {
  if (!has_position(r)) return file;
  if (from_override(r)) return *r.path;
  return *r.path + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

// Sort key for "file order": file positions first, then override-created nodes.
std::tuple<int, unsigned, unsigned> order_of(const toml::source_region& r) {
  if (!has_position(r) || from_override(r)) return {1, 0, 0};
  return {0, r.begin.line, r.begin.column};
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j - 1] + 1, up + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// A real interval with the wording the error messages use.
struct Range {
  double lo = -inf, hi = inf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string text() const {
    if (hi == inf) return (lo_open ? "> " : "≥ ") + format_number(lo);
    if (lo == -inf) return (hi_open ? "< " : "≤ ") + format_number(hi);
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
  }
};
const Range any_real{};
// Speed ratios Ω a run can resolve: below 1e-3 a forcing period spans thousands of natural periods, above 1e3
// the rotor barely responds; either way the integrator's work per period explodes.
const Range speed_range{1e-3, 1e3, false, false};
Range above(double lo) { return {lo, inf, true, false}; }
Range at_least(double lo) { return {lo, inf, false, false}; }

std::string int_range_text(long long lo, long long hi) {
  if (hi == INT_MAX) return "≥ " + std::to_string(lo);
  return "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

std::string options_text(const std::vector<std::string_view>& options) {
  std::vector<std::string> q;
  for (auto o : options) q.push_back(quote(o));
  return "one of " + join(q, ", ");
}

// Reads one TOML table of the study: checks that every key is known, converts and range-checks values,
// and points every error at the value's source position.
class Section {
 public:
  Section(const std::string& file, const toml::table* table, const toml::node* anchor, std::string prefix)
      : file_(file), table_(table), anchor_(anchor), prefix_(std::move(prefix)) {}

  const toml::table* table() const { return table_; }
  const std::string& file() const { return file_; }
  std::string key(std::string_view k) const {
    return prefix_.empty() ? std::string(k) : prefix_ + "." + std::string(k);
  }
  const toml::node* node(std::string_view k) const { return table_ ? table_->get(k) : nullptr; }
  bool has(std::string_view k) const { return node(k) != nullptr; }

  [[noreturn]] void fail(const toml::node* at, const std::string& key, const std::string& message) const {
    const toml::node* s = sourced(at ? at : anchor_);
    throw StudyError(s ? where(s->source(), file_) : file_, key, message);
  }
  [[noreturn]] void fail_value(const toml::node* at, const std::string& key, const std::string& requirement) const {
    fail(at, key, key + " must be " + requirement + " (got " + format_node(*at) + ")");
  }
  [[noreturn]] void fail_missing(std::string_view k, const std::string& why) const {
    fail(nullptr, key(k), key(k) + " must be set (" + why + ")");
  }

  // Every key must be one of `allowed`; the first unknown one in file order is the error.
  void allow(const std::vector<std::string_view>& allowed) const {
    if (!table_) return;
    // An unknown key is reported at the key itself (override-created keys: at their value).
    const auto region_of = [](const toml::key& k, const toml::node& v) -> const toml::source_region& {
      if (has_position(k.source())) return k.source();
      const toml::node* s = sourced(&v);
      return s ? s->source() : k.source();
    };
    const toml::key* first = nullptr;
    const toml::source_region* first_region = nullptr;
    for (const auto& [k, v] : *table_) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) != allowed.end()) continue;
      const toml::source_region& region = region_of(k, v);
      if (!first || order_of(region) < order_of(*first_region)) {
        first = &k;
        first_region = &region;
      }
    }
    if (!first) return;
    const std::string bad = key(first->str());
    std::string hint;
    std::size_t best = 3;
    for (auto a : allowed) {
      const std::size_t d = edit_distance(first->str(), a);
      if (d < best) {
        best = d;
        hint = "did you mean " + key(a) + "?";
      }
    }
    if (hint.empty()) {
      std::vector<std::string> names(allowed.begin(), allowed.end());
      hint = (prefix_.empty() ? std::string("a study") : "[" + prefix_ + "]") + " takes " + join(names, ", ");
    }
    throw StudyError(where(*first_region, file_), bad, "unknown key " + bad + " (" + hint + ")");
  }

  Section sub(std::string_view k) const {
    const toml::node* n = node(k);
    if (n && !n->is_table()) fail_value(n, key(k), "a table");
    return Section(file_, n ? n->as_table() : nullptr, n ? n : anchor_, key(k));
  }

  double number(std::string_view k, double fallback, const Range& range = any_real) const {
    const toml::node* n = node(k);
    return n ? to_number(n, key(k), range) : fallback;
  }
  double required_number(std::string_view k, const std::string& why, const Range& range = any_real) const {
    const toml::node* n = node(k);
    if (!n) fail_missing(k, why);
    return to_number(n, key(k), range);
  }
  double to_number(const toml::node* n, const std::string& key, const Range& range) const {
    double v = 0.0;
    if (auto i = n->as_integer())
      v = static_cast<double>(i->get());
    else if (auto f = n->as_floating_point())
      v = f->get();
    else
      fail_value(n, key, "a number");
    if (!std::isfinite(v)) fail_value(n, key, "finite");
    if (!range.contains(v)) fail_value(n, key, range.text());
    return v;
  }

  int integer(std::string_view k, int fallback, long long lo, long long hi = INT_MAX) const {
    const toml::node* n = node(k);
    return n ? to_integer(n, key(k), lo, hi) : fallback;
  }
  int to_integer(const toml::node* n, const std::string& key, long long lo, long long hi = INT_MAX) const {
    auto i = n->as_integer();
    if (!i) fail_value(n, key, "an integer");
    if (i->get() < lo || i->get() > hi) fail_value(n, key, int_range_text(lo, hi));
    return static_cast<int>(i->get());
  }

  bool boolean(std::string_view k, bool fallback) const {
    const toml::node* n = node(k);
    if (!n) return fallback;
    if (!n->is_boolean()) fail_value(n, key(k), "true or false");
    return n->as_boolean()->get();
  }

  std::string string(std::string_view k, std::string fallback, bool non_empty = false) const {
    const toml::node* n = node(k);
    if (!n) return fallback;
    return to_string(n, key(k), non_empty);
  }
  std::string to_string(const toml::node* n, const std::string& key, bool non_empty) const {
    if (!n->is_string()) fail_value(n, key, "a string");
    std::string s = n->as_string()->get();
    if (non_empty && s.empty()) fail_value(n, key, "a non-empty string");
    return s;
  }

  std::string choice(std::string_view k, std::string fallback, const std::vector<std::string_view>& options) const {
    const toml::node* n = node(k);
    return n ? to_choice(n, key(k), options) : fallback;
  }
  std::string to_choice(const toml::node* n, const std::string& key,
                        const std::vector<std::string_view>& options) const {
    if (!n->is_string() || std::find(options.begin(), options.end(), n->as_string()->get()) == options.end())
      fail_value(n, key, options_text(options));
    return n->as_string()->get();
  }

  const toml::array* array(std::string_view k, const std::string& requirement) const {
    const toml::node* n = node(k);
    if (n && !n->is_array()) fail_value(n, key(k), requirement);
    return n ? n->as_array() : nullptr;
  }

  // A list of distinct strings, each from `options`.
  std::vector<std::string> choices(std::string_view k, std::vector<std::string> fallback,
                                   const std::vector<std::string_view>& options, bool non_empty) const {
    const toml::array* a = array(k, "an array of " + options_text(options));
    if (!a) return fallback;
    if (non_empty && a->empty()) fail_value(node(k), key(k), "a non-empty array of " + options_text(options));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string item_key = key(k) + "[" + std::to_string(i) + "]";
      std::string v = to_choice(a->get(i), item_key, options);
      if (std::find(out.begin(), out.end(), v) != out.end())
        fail_value(a->get(i), item_key, "distinct from the items before it");
      out.push_back(std::move(v));
    }
    return out;
  }

 private:
  const std::string& file_;
  const toml::table* table_;  // null when the file has no such table
  const toml::node* anchor_;  // where a missing key is reported: the table, or the nearest one that exists
  std::string prefix_;        // dotted key of this table, "" for the top level
};

const toml::node* find_path(const toml::table& root, const std::string& dotted) {
  const toml::node* n = &root;
  std::size_t start = 0;
  while (n) {
    const std::size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    n = n->is_table() ? n->as_table()->get(part) : nullptr;
    if (dot == std::string::npos) return n;
    start = dot + 1;
  }
  return nullptr;
}

// validate() names keys as model.X / controller.X; point at the study key and its value.
[[noreturn]] void report_parameter_error(const Section& top, const ParameterError& e, const std::string& controller,
                                         const toml::node* fallback) {
  std::string key = e.key();
  const std::string generic = "controller.";
  if (key.starts_with(generic)) key = "controller." + controller + "." + key.substr(generic.size());
  const std::string what = e.what();
  const std::string prefix = e.key() + " must be ";
  const std::size_t got = what.rfind(" (got ");
  const std::string requirement = what.starts_with(prefix) && got != std::string::npos && got > prefix.size()
                                      ? what.substr(prefix.size(), got - prefix.size())
                                      : what;
  const toml::node* n = find_path(*top.table(), key);
  top.fail(n ? n : fallback, key,
           key + " must be " + requirement + " (got " + (n ? format_node(*n) : format_number(e.value())) + ")");
}

bool is_controller_name(std::string_view s) {
  if (s.empty() || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-'; });
}

bool is_bare_key(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

// A value with none of TOML's structural characters: `--set figures.preset=journal-page` means the string.
bool is_bare_word(std::string_view s) {
  return !s.empty() && std::none_of(s.begin(), s.end(), [](char c) {
    return std::string_view("\"'[]{}\\=#,").find(c) != std::string_view::npos ||
           std::iscntrl(static_cast<unsigned char>(c));
  });
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t") - b + 1));
}

// Put one `KEY=VALUE` into the parsed file, creating tables as needed; the value keeps "--set KEY=VALUE"
// as its source path, so any later error names the override.
void apply_override(toml::table& root, const std::string& text) {
  const std::string origin = std::string(override_prefix) + text;
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) throw StudyError(origin, "", "an override must read KEY=VALUE (e.g. model.U=0.25)");
  const std::string key = trim(std::string_view(text).substr(0, eq));
  const std::string value = trim(std::string_view(text).substr(eq + 1));
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (!std::all_of(parts.begin(), parts.end(), [](const std::string& p) { return is_bare_key(p); }))
    throw StudyError(origin, key, "KEY must be a dotted study key such as model.U (got " + quote(key) + ")");
  if (value.empty()) throw StudyError(origin, key, key + " must be given a TOML value (got nothing)");

  check_toml_shape("x = " + value, origin);
  toml::table doc;
  try {
    doc = toml::parse("x = " + value, std::string_view(origin));
  } catch (const toml::parse_error& e) {
    if (!is_bare_word(value))
      throw StudyError(origin, key,
                       key + " must be a TOML value (got " + value + ": " + std::string(e.description()) + ")");
    doc = toml::parse("x = " + quote(value), std::string_view(origin));
  }
  if (doc.size() != 1 || !doc.get("x"))
    throw StudyError(origin, key, key + " must be a single TOML value (got " + quote(value) + ")");

  toml::table* table = &root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked += (i ? "." : "") + parts[i];
    toml::node* child = table->get(parts[i]);
    if (!child) child = &table->insert(parts[i], toml::table{}).first->second;
    if (!child->is_table())
      throw StudyError(origin, walked,
                       walked + " must be a table to set " + key + " (got " + format_node(*child) + ")");
    table = child->as_table();
  }
  doc.get("x")->visit([&](auto& node) { table->insert_or_assign(parts.back(), std::move(node)); });
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::string name = path.string();
  if (!std::filesystem::exists(path, ec)) throw StudyError(name, "", "cannot read study file (no such file)");
  if (std::filesystem::is_directory(path, ec)) throw StudyError(name, "", "cannot read study file (it is a directory)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw StudyError(name, "", "cannot read study file");
  return text.str();
}

void read_model(const Section& top, Study& study) {
  const Section m = top.sub("model");
  m.allow({"U", "Kc", "mu", "clearance", "alpha", "W", "saturation"});
  RotorParams& r = study.rotor;
  const RotorParams defaults;
  r.U = m.number("U", defaults.U);
  r.Kc = m.number("Kc", defaults.Kc);
  r.mu = m.number("mu", defaults.mu);
  r.clearance = m.number("clearance", defaults.clearance);
  r.alpha = m.number("alpha", defaults.alpha);
  r.W = m.number("W", defaults.W);
  const Section s = m.sub("saturation");
  s.allow({"enabled", "i_max"});
  r.saturation.enabled = s.boolean("enabled", defaults.saturation.enabled);
  r.saturation.i_max = s.number("i_max", defaults.saturation.i_max);
  try {
    validate(r);
  } catch (const ParameterError& e) {
    report_parameter_error(top, e, "", m.table() ? static_cast<const toml::node*>(m.table()) : nullptr);
  }
}

void read_controllers(const Section& top, Study& study) {
  const Section all = top.sub("controller");
  if (!all.table() || all.table()->empty())
    throw StudyError(all.table() ? where(all.table()->source(), all.file()) : all.file(), "controller",
                     "a study needs at least one [controller.NAME] table (got none)");
  std::vector<std::pair<std::tuple<int, unsigned, unsigned>, ControllerSpec>> found;
  for (const auto& [k, v] : *all.table()) {
    const std::string name(k.str());
    const std::string key = "controller." + name;
    if (name.size() > max_controller_name)
      throw StudyError(where(has_position(k.source()) ? k.source() : sourced(&v)->source(), all.file()), key,
                       "controller name " + quote(name.substr(0, 20) + "…") + " is " + std::to_string(name.size()) +
                           " characters long; at most " + std::to_string(max_controller_name) +
                           " (it names figure files)");
    if (!is_controller_name(name) || name == "compare")
      throw StudyError(where(has_position(k.source()) ? k.source() : sourced(&v)->source(), all.file()), key,
                       "controller name " + quote(name) +
                           " must be lowercase letters, digits and '-', starting with a letter, and not \"compare\"");
    if (!v.is_table()) all.fail_value(&v, key, "a table");
    const Section c(all.file(), v.as_table(), &v, key);
    c.allow({"kind", "label", "calibrated", "p", "d", "P1", "P2"});
    if (!c.has("kind")) c.fail_missing("kind", "\"pd\" or \"tvs\"");
    ControllerSpec spec;
    spec.name = name;
    const bool pd = c.to_choice(c.node("kind"), c.key("kind"), {"pd", "tvs"}) == "pd";
    const std::vector<std::string_view> own =
        pd ? std::vector<std::string_view>{"p", "d"} : std::vector<std::string_view>{"P1", "P2", "d"};
    const std::string takes = pd ? "a \"pd\" controller takes p and d" : "a \"tvs\" controller takes P1, P2 and d";
    for (std::string_view gain : {"p", "P1", "P2"})
      if (c.has(gain) && std::find(own.begin(), own.end(), gain) == own.end())
        c.fail(c.node(gain), c.key(gain), c.key(gain) + " does not belong to this controller (" + takes + ")");
    spec.gains.kind = pd ? ControllerKind::pd : ControllerKind::tvs;
    if (pd) {
      spec.gains.p = c.required_number("p", takes);
    } else {
      spec.gains.P1 = c.required_number("P1", takes);
      spec.gains.P2 = c.required_number("P2", takes);
    }
    spec.gains.d = c.required_number("d", takes);
    spec.label = c.string("label", upper(name), true);
    spec.calibrated = c.boolean("calibrated", true);
    try {
      validate(study.rotor, spec.gains);
    } catch (const ParameterError& e) {
      report_parameter_error(top, e, name, &v);
    }
    found.emplace_back(order_of(sourced(&v) ? sourced(&v)->source() : v.source()), std::move(spec));
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, spec] : found) {
    for (const ControllerSpec& before : study.controllers)
      if (before.label == spec.label) {
        const std::string key = "controller." + spec.name + ".label";
        const toml::node* at = find_path(*top.table(), key);
        top.fail(at ? at : find_path(*top.table(), "controller." + spec.name), key,
                 key + " must differ from controller." + before.name + "'s label (got " + quote(spec.label) + ")");
      }
    study.controllers.push_back(std::move(spec));
  }
  // Figure and data files are named <controller>-<kind>[-<Ω>]: refuse names that would make two coincide.
  std::vector<std::string> names;
  for (const ControllerSpec& c : study.controllers) names.push_back(c.name);
  if (const auto clash = figure_name_collision(names)) {
    const std::string key = "controller." + clash->second;
    const toml::node* at = find_path(*top.table(), key);
    top.fail(at, key,
             "controller name " + quote(clash->second) + " must not make figure names ambiguous: it and " +
                 (clash->first == "compare" ? std::string("the comparison figures")
                                            : "controller " + quote(clash->first)) +
                 " would both write " + quote(clash->stem + "[-Ω].*") + "; rename one of them");
  }
}

void read_simulation(const Section& top, Study& study) {
  const Section s = top.sub("simulation");
  s.allow({"initial_state", "section_phase", "transient_periods", "min_transient_periods", "settle_tol",
           "section_points", "samples_per_period", "tolerance", "method", "steps_per_period", "step_budget",
           "restart"});
  SimulationSettings& sim = study.simulation;
  if (const toml::array* a = s.array("initial_state", "an array of 4 numbers [x, y, x', y']")) {
    if (a->size() != 4)
      s.fail_value(s.node("initial_state"), s.key("initial_state"), "an array of 4 numbers [x, y, x', y']");
    for (std::size_t i = 0; i < 4; ++i) {
      // x and y must start inside the magnet gap (|x|, |y| < 1).
      const Range range = i < 2 ? Range{-1.0, 1.0, true, true} : any_real;
      sim.initial_state[static_cast<Eigen::Index>(i)] =
          s.to_number(a->get(i), s.key("initial_state") + "[" + std::to_string(i) + "]", range);
    }
  }
  sim.section_phase = s.number("section_phase", sim.section_phase);
  sim.transient_periods = s.integer("transient_periods", sim.transient_periods, 1, max_periods);
  sim.min_transient_periods = s.integer("min_transient_periods", sim.min_transient_periods, 0, max_periods);
  if (sim.min_transient_periods > sim.transient_periods) {
    const bool cap_given = s.has("transient_periods") && !s.has("min_transient_periods");
    const std::string key = s.key(cap_given ? "transient_periods" : "min_transient_periods");
    const std::string requirement =
        cap_given ? "≥ simulation.min_transient_periods = " + std::to_string(sim.min_transient_periods)
                  : "≤ simulation.transient_periods = " + std::to_string(sim.transient_periods);
    s.fail_value(s.node(cap_given ? "transient_periods" : "min_transient_periods"), key, requirement);
  }
  sim.settle_tol = s.number("settle_tol", sim.settle_tol, above(0.0));
  sim.section_points = s.integer("section_points", sim.section_points, 1, max_points);
  sim.samples_per_period = s.integer("samples_per_period", sim.samples_per_period, 8, 4096);
  // Below 1e-13 the error target is under double rounding of the state: the step size collapses.
  const double tolerance = s.number("tolerance", sim.solver.rtol, Range{1e-13, 1e-3, false, false});
  sim.solver.rtol = tolerance;
  sim.solver.atol = tolerance / 100.0;
  sim.solver.method = s.choice("method", "dopri5", {"dopri5", "rk4"}) == "rk4" ? Method::rk4 : Method::dopri5;
  sim.solver.steps_per_period = s.integer("steps_per_period", sim.solver.steps_per_period, 16, 1000000);
  sim.solver.step_budget = s.integer("step_budget", static_cast<int>(sim.solver.step_budget), 1, 2000000000);
  study.restart = s.choice("restart", "continue", {"continue", "rest"}) == "rest" ? Restart::from_rest
                                                                                  : Restart::continue_from_previous;
}

void read_sweep(const Section& top, Study& study) {
  const Section s = top.sub("sweep");
  s.allow({"from", "to", "count", "directions", "section_points", "onset_tol"});
  SweepSpec& sw = study.sweep;
  sw.from = s.number("from", sw.from, speed_range);
  sw.to = s.number("to", sw.to, speed_range);
  if (!(sw.to > sw.from)) {
    if (s.has("to")) s.fail_value(s.node("to"), s.key("to"), "> sweep.from = " + format_number(sw.from));
    s.fail_value(s.node("from"), s.key("from"), "< sweep.to = " + format_number(sw.to));
  }
  sw.count = s.integer("count", sw.count, 2, max_sweep_speeds);
  sw.directions = s.choices("directions", sw.directions, {"up", "down"}, true);
  sw.section_points = s.integer("section_points", study.simulation.section_points, 1, max_points);
  sw.onset_tol = s.number("onset_tol", sw.onset_tol, above(0.0));
}

void read_detail(const Section& top, Study& study) {
  const Section s = top.sub("detail");
  s.allow({"speeds", "reasons", "spectrum_periods"});
  if (const toml::array* a = s.array("speeds", "an array of speeds Ω > 0")) {
    study.detail.speeds.clear();
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string key = s.key("speeds") + "[" + std::to_string(i) + "]";
      const double omega = s.to_number(a->get(i), key, speed_range);
      if (std::find(study.detail.speeds.begin(), study.detail.speeds.end(), omega) != study.detail.speeds.end())
        s.fail_value(a->get(i), key, "distinct from the speeds before it");
      study.detail.speeds.push_back(omega);
    }
  }
  if (const toml::array* a = s.array("reasons", "an array of strings, one per detail speed")) {
    if (a->size() != study.detail.speeds.size())
      s.fail_value(s.node("reasons"), s.key("reasons"),
                   "an array of " + std::to_string(study.detail.speeds.size()) + " strings, one per detail.speeds entry");
    study.detail.reasons.clear();
    for (std::size_t i = 0; i < a->size(); ++i)
      study.detail.reasons.push_back(s.to_string(a->get(i), s.key("reasons") + "[" + std::to_string(i) + "]", false));
  }
  study.detail.spectrum_periods = s.integer("spectrum_periods", study.detail.spectrum_periods, 8, 65536);
}

// Raster figures must fit Cairo's image surfaces (32767 pixels a side) and memory: checked before any
// computation, not discovered when the first PNG is encoded. The comparison figure stacks one panel row
// per controller.
void check_pixel_size(const Section& s, const Study& study) {
  const FigureSpec& f = study.figures;
  const double preset_w = f.preset == "screen" ? 480 : f.preset == "journal-column" ? 3.5 * 72 : 7.16 * 72;
  const double preset_h = f.preset == "screen" ? 320 : f.preset == "journal-column" ? 2.5 * 72 : 3.0 * 72;
  const double rows = std::max<double>(2, static_cast<double>(study.controllers.size()));
  const double scale = f.dpi / 72.0;
  const double w = std::ceil((f.width_pt > 0 ? f.width_pt : preset_w) * scale);
  const double h = std::ceil((f.height_pt > 0 ? f.height_pt : preset_h) * rows * scale);
  constexpr double max_side = 32767, max_pixels = 1e8;
  if (w <= max_side && h <= max_side && w * h <= max_pixels) return;
  const toml::node* at = s.has("dpi") ? s.node("dpi") : s.node("size");
  const std::string key = s.has("dpi") ? s.key("dpi") : s.key("size");
  s.fail(at, key,
         "figures.dpi = " + std::to_string(f.dpi) + " at this size makes raster figures of up to " + format_number(w) +
             " × " + format_number(h) + " pixels; at most " + format_number(max_side) + " pixels a side and " +
             format_number(max_pixels) + " pixels in all (lower figures.dpi or figures.size)");
}

void read_figures(const Section& top, Study& study) {
  const Section s = top.sub("figures");
  s.allow({"preset", "size", "dpi", "font", "formats", "include", "cascade_speeds", "windows", "poincare_plane"});
  FigureSpec& f = study.figures;
  const std::string size = "an array of 2 integers [width, height] in points";
  if (const toml::array* a = s.array("size", size)) {
    if (a->size() != 2) s.fail_value(s.node("size"), s.key("size"), size);
    f.width_pt = s.to_integer(a->get(0), s.key("size") + "[0]", 100, 2000);
    f.height_pt = s.to_integer(a->get(1), s.key("size") + "[1]", 80, 2000);
  }
  f.preset = s.choice("preset", f.preset, {"screen", "journal-column", "journal-page"});
  f.dpi = s.integer("dpi", f.dpi, 50, 1200);
  f.font = s.string("font", f.font, true);
  f.formats = s.choices("formats", f.formats, {"png", "svg", "pdf"}, true);
  f.include = s.choices("include", f.include, {figure_kinds.begin(), figure_kinds.end()}, false);
  f.cascade_speeds = s.integer("cascade_speeds", f.cascade_speeds, 2, 1000);
  f.poincare_plane = s.choice("poincare_plane", f.poincare_plane, {"x-y", "x-xdot", "both"});
  const std::string window = "an array of windows [[from, to], …] inside the sweep";
  if (const toml::array* a = s.array("windows", window)) {
    const Range in_sweep{study.sweep.from, study.sweep.to, false, false};
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string key = s.key("windows") + "[" + std::to_string(i) + "]";
      const toml::array* w = a->get(i)->as_array();
      if (!w || w->size() != 2)
        s.fail_value(a->get(i), key, "an array [from, to] of two speeds (Ω_from < Ω_to)");
      const double from = s.to_number(w->get(0), key + "[0]", in_sweep);
      const double to = s.to_number(w->get(1), key + "[1]", in_sweep);
      if (!(to > from)) s.fail_value(w->get(1), key + "[1]", "> " + key + "[0] = " + format_number(from));
      f.windows.push_back({from, to});
    }
  }
  check_pixel_size(s, study);
}

void read_stability(const Section& top, Study& study) {
  const Section s = top.sub("stability");
  s.allow({"mathieu_P2_max", "mathieu_grid", "floquet"});
  StabilitySpec& st = study.stability;
  st.mathieu_P2_max = s.number("mathieu_P2_max", st.mathieu_P2_max, above(0.0));
  const std::string grid = "an array of 2 integers [nOmega, nP2]";
  if (const toml::array* a = s.array("mathieu_grid", grid)) {
    if (a->size() != 2) s.fail_value(s.node("mathieu_grid"), s.key("mathieu_grid"), grid);
    st.mathieu_omega_count = s.to_integer(a->get(0), s.key("mathieu_grid") + "[0]", 2, 2000);
    st.mathieu_P2_count = s.to_integer(a->get(1), s.key("mathieu_grid") + "[1]", 2, 2000);
  }
  st.floquet = s.boolean("floquet", st.floquet);
}

// "period-n" (n ≥ 1) and the named classes; "synchronous" is period-1.
bool parse_class(std::string_view text, PaperInterval& out) {
  if (text == "synchronous") text = "period-1";
  if (text.starts_with("period-")) {
    const std::string_view digits = text.substr(7);
    int n = 0;
    const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (r.ec != std::errc() || r.ptr != digits.data() + digits.size() || n < 1 || digits[0] == '0') return false;
    out.cls = "period-" + std::to_string(n);
    out.period = n;
    return true;
  }
  if (text == "quasi-periodic" || text == "chaotic" || text == "struck-stator") {
    out.cls = std::string(text);
    out.period = 0;
    return true;
  }
  return false;
}

void read_paper_figures(const Section& s, Study& study, const std::string& known) {
  const toml::array* figures = s.array("figures", "an array of tables ([[paper.figures]])");
  if (!figures) return;
  for (std::size_t i = 0; i < figures->size(); ++i) {
    const toml::node* n = figures->get(i);
    const std::string key = s.key("figures") + "[" + std::to_string(i) + "]";
    if (!n->is_table()) s.fail_value(n, key, "a table");
    const Section t(s.file(), n->as_table(), n, key);
    t.allow({"number", "shows", "controller", "omega", "class", "caption"});
    const std::string why = "a paper figure needs number, shows and controller";
    PaperFigure figure;
    if (!t.has("number")) t.fail_missing("number", why);
    figure.number = t.to_string(t.node("number"), t.key("number"), true);
    for (const PaperFigure& before : study.paper.figures)
      if (before.number == figure.number) t.fail_value(t.node("number"), t.key("number"), "distinct from the figures before it");
    if (!t.has("shows")) t.fail_missing("shows", why);
    const std::string shows = t.to_choice(t.node("shows"), t.key("shows"), {"bifurcation", "orbit", "spectrum", "poincare"});
    figure.shows = shows == "orbit"      ? PaperFigureShows::orbit
                   : shows == "spectrum" ? PaperFigureShows::spectrum
                   : shows == "poincare" ? PaperFigureShows::poincare
                                         : PaperFigureShows::bifurcation;
    if (!t.has("controller")) t.fail_missing("controller", why);
    figure.controller = t.to_string(t.node("controller"), t.key("controller"), true);
    if (!study.find_controller(figure.controller)) t.fail_value(t.node("controller"), t.key("controller"), known);
    if (figure.shows != PaperFigureShows::bifurcation) {
      if (!t.has("omega")) t.fail_missing("omega", "an " + shows + " figure is at one speed, one of detail.speeds");
      const double omega = t.to_number(t.node("omega"), t.key("omega"), above(0.0));
      if (std::find(study.detail.speeds.begin(), study.detail.speeds.end(), omega) == study.detail.speeds.end())
        t.fail_value(t.node("omega"), t.key("omega"), "one of detail.speeds");
      figure.omega = omega;
    } else if (t.has("omega")) {
      t.fail(t.node("omega"), t.key("omega"), t.key("omega") + " does not belong to a bifurcation figure (it spans the sweep)");
    }
    if (const toml::node* cls = t.node("class")) {
      PaperInterval parsed;
      if (!cls->is_string() || !parse_class(cls->as_string()->get(), parsed))
        t.fail_value(cls, t.key("class"),
                     "one of \"period-n\" (n ≥ 1), \"synchronous\", \"quasi-periodic\", \"chaotic\", \"struck-stator\"");
      figure.cls = parsed.cls;
      figure.period = parsed.period;
    }
    figure.caption = t.string("caption", "");
    study.paper.figures.push_back(std::move(figure));
  }
}

void read_paper(const Section& top, Study& study) {
  const Section s = top.sub("paper");
  s.allow({"onset", "delay", "intervals", "figures", "onset_tolerance", "delay_tolerance"});
  study.paper.onset_tolerance = s.number("onset_tolerance", study.paper.onset_tolerance, above(0.0));
  study.paper.delay_tolerance = s.number("delay_tolerance", 2.0 * study.paper.onset_tolerance, above(0.0));
  std::vector<std::string> names;
  for (const auto& c : study.controllers) names.push_back(c.name);
  const std::string known = "a controller of the study (" + join(names, ", ") + ")";
  const Section onset = s.sub("onset");
  if (onset.table())
    for (const auto& [k, v] : *onset.table()) {
      const std::string key = onset.key(k.str());
      if (!study.find_controller(k.str()))
        throw StudyError(where(has_position(k.source()) ? k.source() : sourced(&v)->source(), s.file()), key,
                         key + " must name " + known + " (got " + quote(k.str()) + ")");
      study.paper.onset[std::string(k.str())] = onset.to_number(&v, key, above(0.0));
    }
  if (s.has("delay")) study.paper.delay = s.number("delay", 0.0);
  read_paper_figures(s, study, known);
  const toml::array* intervals = s.array("intervals", "an array of tables ([[paper.intervals]])");
  if (!intervals) return;
  for (std::size_t i = 0; i < intervals->size(); ++i) {
    const toml::node* n = intervals->get(i);
    const std::string key = s.key("intervals") + "[" + std::to_string(i) + "]";
    if (!n->is_table()) s.fail_value(n, key, "a table");
    const Section t(s.file(), n->as_table(), n, key);
    t.allow({"controller", "from", "to", "class", "source"});
    PaperInterval interval;
    const std::string why = "an interval needs controller, from, to and class";
    if (!t.has("controller")) t.fail_missing("controller", why);
    interval.controller = t.to_string(t.node("controller"), t.key("controller"), true);
    if (!study.find_controller(interval.controller)) t.fail_value(t.node("controller"), t.key("controller"), known);
    interval.from = t.required_number("from", why, at_least(0.0));
    interval.to = t.required_number("to", why, above(interval.from));
    if (!t.has("class")) t.fail_missing("class", why);
    const toml::node* cls = t.node("class");
    if (!cls->is_string() || !parse_class(cls->as_string()->get(), interval))
      t.fail_value(cls, t.key("class"),
                   "one of \"period-n\" (n ≥ 1), \"synchronous\", \"quasi-periodic\", \"chaotic\", \"struck-stator\"");
    interval.source = t.string("source", "");
    study.paper.intervals.push_back(std::move(interval));
  }
}

// [[map]] tables: their fields as strings; report/map_study.cpp checks them against the study.
void read_maps(const Section& top, Study& study) {
  const toml::array* maps = top.array("map", "an array of tables ([[map]])");
  if (!maps) return;
  for (std::size_t i = 0; i < maps->size(); ++i) {
    const toml::node* n = maps->get(i);
    const std::string key = "map[" + std::to_string(i) + "]";
    if (!n->is_table()) top.fail_value(n, key, "a table");
    const Section t(top.file(), n->as_table(), n, key);
    t.allow({"controller", "param", "omega", "direction"});
    const std::string why = "a map needs controller and param = \"KEY=FROM:TO:COUNT\"";
    MapRequest map;
    if (!t.has("controller")) t.fail_missing("controller", why);
    map.controller = t.to_string(t.node("controller"), t.key("controller"), true);
    if (!study.find_controller(map.controller)) t.fail_value(t.node("controller"), t.key("controller"), "a controller of the study");
    if (!t.has("param")) t.fail_missing("param", why);
    map.param = t.to_string(t.node("param"), t.key("param"), true);
    map.omega = t.string("omega", "");
    map.direction = t.choice("direction", "", {"up", "down", "both"});
    const toml::node* at = sourced(t.node("param"));
    map.where = at ? where(at->source(), top.file()) : top.file();
    study.maps.push_back(std::move(map));
  }
}

// A plain folder name whirl may create: not ".", "..", the cache's name or hidden, at most 100 characters.
bool is_report_name(std::string_view s) {
  return !s.empty() && s.size() <= 100 && s.front() != '.' && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
}
constexpr const char* report_name_rule =
    "a folder name of at most 100 letters, digits, '-', '_' and '.', not starting with '.' (so not \".\", \"..\" or "
    "\".whirl-cache\")";

}  // namespace

namespace {

// toml++ parses nested tables and arrays recursively: a hostile file (a 50,000-level header, an array
// nested 50,000 deep) overflows the stack. Lines, nesting and size are bounded before it parses.
void check_toml_shape(const std::string& text, const std::string& file) {
  constexpr std::size_t max_bytes = 4 << 20, max_line = 4096;
  constexpr int max_depth = 32, max_key_parts = 32;
  if (text.size() > max_bytes)
    throw StudyError(file, "", "the study file is " + std::to_string(text.size()) + " bytes; at most " +
                                   std::to_string(max_bytes) + " (a study is a few kilobytes)");
  std::size_t line = 1, line_start = 0;
  int depth = 0, key_parts = 1;
  bool at_key = true;    // before the first '=' of a line (or in a [header])
  char quote_char = 0;   // inside a string: its quote
  bool multiline = false;
  const auto fail = [&](std::size_t at, const std::string& message) {
    throw StudyError(file + ":" + std::to_string(line) + ":" + std::to_string(at - line_start + 1), "", message);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      if (i - line_start > max_line) fail(line_start, "line " + std::to_string(line) + " is longer than " + std::to_string(max_line) + " characters");
      ++line;
      line_start = i + 1;
      if (!quote_char && depth == 0) at_key = true, key_parts = 1;
      continue;
    }
    if (quote_char) {
      if (c == '\\' && quote_char == '"') ++i;
      else if (c == quote_char && (!multiline || text.compare(i, 3, std::string(3, quote_char)) == 0)) {
        if (multiline) i += 2;
        quote_char = 0;
      }
      continue;
    }
    if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      multiline = text.compare(i, 3, std::string(3, c)) == 0;
      if (multiline) i += 2;
      quote_char = c;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) fail(i, "tables or arrays nest deeper than " + std::to_string(max_depth) + " levels");
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    } else if (c == '=' && depth == 0) {
      at_key = false;
    } else if (c == '.' && at_key) {
      if (++key_parts > max_key_parts) fail(i, "a key has more than " + std::to_string(max_key_parts) + " dotted parts");
    }
  }
  if (text.size() - line_start > max_line) fail(line_start, "line " + std::to_string(line) + " is longer than " + std::to_string(max_line) + " characters");
}

}  // namespace

std::vector<double> SweepSpec::omegas() const {
  std::vector<double> out(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i)
    out[static_cast<std::size_t>(i)] = i == count - 1 ? to : from + (to - from) * i / (count - 1);
  return out;
}

bool FigureSpec::wants(std::string_view kind) const {
  return std::find(include.begin(), include.end(), kind) != include.end();
}

bool FigureSpec::wants_format(std::string_view format) const {
  return std::find(formats.begin(), formats.end(), format) != formats.end();
}

const ControllerSpec* Study::find_controller(std::string_view wanted) const {
  for (const ControllerSpec& c : controllers)
    if (c.name == wanted) return &c;
  return nullptr;
}

const char* to_string(PaperFigureShows shows) {
  switch (shows) {
    case PaperFigureShows::orbit: return "orbit";
    case PaperFigureShows::spectrum: return "spectrum";
    case PaperFigureShows::poincare: return "poincare";
    case PaperFigureShows::bifurcation: break;
  }
  return "bifurcation";
}

const char* to_string(Restart restart) { return restart == Restart::from_rest ? "rest" : "continue"; }

Study load_study(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
  Study study;
  study.path = path;
  study.text = read_file(path);
  const std::string file = path.string();

  check_toml_shape(study.text, file);
  toml::table root;
  try {
    root = toml::parse(study.text, std::string_view(file));
  } catch (const toml::parse_error& e) {
    throw StudyError(where(e.source(), file), "", std::string(e.description()));
  }
  for (const std::string& o : overrides) apply_override(root, o);
  study.overrides = overrides;

  const Section top(file, &root, &root, "");
  top.allow({"title", "description", "report", "model", "controller", "simulation", "sweep", "detail", "figures",
             "stability", "paper", "map"});
  const Section report = top.sub("report");
  report.allow({"name", "jobs", "notice", "handout_paper", "handout_pages"});
  study.name = path.stem().string();
  if (const toml::node* n = report.node("name")) {
    study.name = report.to_string(n, report.key("name"), true);
    if (!is_report_name(study.name)) report.fail_value(n, report.key("name"), report_name_rule);
  } else if (!is_report_name(study.name)) {
    throw StudyError(file, "report.name",
                     "report.name defaults to the file's stem " + quote(study.name) + ", which must be " +
                         report_name_rule + "; set [report] name");
  }
  study.jobs = report.integer("jobs", 0, 0, 1024);
  study.notice = report.string("notice", "");
  study.handout.paper = report.choice("handout_paper", "a4", {"a4", "letter"}) == "letter" ? PaperSize::letter : PaperSize::a4;
  study.handout.max_pages = report.integer("handout_pages", study.handout.max_pages, 2, 200);
  study.title = top.string("title", study.name);
  study.description = top.string("description", "");

  read_model(top, study);
  read_controllers(top, study);
  read_simulation(top, study);
  read_sweep(top, study);
  read_detail(top, study);
  read_figures(top, study);
  read_stability(top, study);
  read_paper(top, study);
  read_maps(top, study);
  return study;
}

}  // namespace whirl
