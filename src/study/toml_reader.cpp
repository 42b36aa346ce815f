#include "study/toml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "base/number_text.hpp"

namespace whirl::toml_reader {

namespace {

bool from_override(const toml::source_region& r) { return r.path && r.path->starts_with(override_prefix); }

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

std::string int_range_text(long long lo, long long hi) {
  if (hi == INT_MAX) return "≥ " + std::to_string(lo);
  return "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

std::string options_text(const std::vector<std::string_view>& options) {
  std::vector<std::string> q;
  for (auto o : options) q.push_back(quote(o));
  return "one of " + join(q, ", ");
}

}  // namespace

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A node as the user wrote it, compactly: 0, 0.0, "abc", [0.1, 0], true, a table.
std::string format_node(const toml::node& n) {
  if (auto s = n.as_string()) return quote(s->get());
  if (auto i = n.as_integer()) return std::to_string(i->get());
  if (auto f = n.as_floating_point()) {
    std::string text = round_trip_text(f->get());
    // Keep a float looking like one, so "must be an integer (got 20.0)" makes sense.
    if (text.find_first_of(".en") == std::string::npos) text += ".0";
    return text;
  }
  if (auto b = n.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = n.as_array()) {
    std::vector<std::string> items;
    for (const auto& item : *a) items.push_back(format_node(item));
    std::string text = "[";  // (not "[" + join(…): GCC 12 warns falsely of overlapping copies in that form)
    text += join(items, ", ");
    return text + "]";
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

std::string Range::text() const {
  if (hi == inf) return (lo_open ? "> " : "≥ ") + round_trip_text(lo);
  if (lo == -inf) return (hi_open ? "< " : "≤ ") + round_trip_text(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + round_trip_text(lo) + ", " + round_trip_text(hi) +
         (hi_open ? ")" : "]");
}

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

// toml++ parses nested tables and arrays recursively: a hostile file (a 50,000-level header, an array
// nested 50,000 deep) overflows the stack. Lines, nesting and size are bounded before it parses.
void check_toml_shape(const std::string& text, const std::string& file) {
  constexpr std::size_t max_bytes = 4 << 20, max_line = 4096;
  constexpr int max_depth = 32, max_key_parts = 32;
  if (text.size() > max_bytes)
    throw StudyError(file, "",
                     "the study file is " + std::to_string(text.size()) + " bytes; at most " +
                         std::to_string(max_bytes) + " (a study is a few kilobytes)");
  std::size_t line = 1, line_start = 0;
  int depth = 0, key_parts = 1;
  bool at_key = true;   // before the first '=' of a line (or in a [header])
  char quote_char = 0;  // inside a string: its quote
  bool multiline = false;
  const auto fail = [&](std::size_t at, const std::string& message) {
    throw StudyError(file + ":" + std::to_string(line) + ":" + std::to_string(at - line_start + 1), "", message);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      if (i - line_start > max_line)
        fail(line_start,
             "line " + std::to_string(line) + " is longer than " + std::to_string(max_line) + " characters");
      ++line;
      line_start = i + 1;
      if (!quote_char && depth == 0) at_key = true, key_parts = 1;
      continue;
    }
    if (quote_char) {
      if (c == '\\' && quote_char == '"')
        ++i;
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
      if (++key_parts > max_key_parts)
        fail(i, "a key has more than " + std::to_string(max_key_parts) + " dotted parts");
    }
  }
  if (text.size() - line_start > max_line)
    fail(line_start, "line " + std::to_string(line) + " is longer than " + std::to_string(max_line) + " characters");
}

std::string Section::key(std::string_view k) const {
  return prefix_.empty() ? std::string(k) : prefix_ + "." + std::string(k);
}

void Section::fail(const toml::node* at, const std::string& key, const std::string& message) const {
  const toml::node* s = sourced(at ? at : anchor_);
  throw StudyError(s ? where(s->source(), file_) : file_, key, message);
}

void Section::fail_value(const toml::node* at, const std::string& key, const std::string& requirement) const {
  fail(at, key, key + " must be " + requirement + " (got " + format_node(*at) + ")");
}

void Section::fail_missing(std::string_view k, const std::string& why) const {
  fail(nullptr, key(k), key(k) + " must be set (" + why + ")");
}

void Section::allow(const std::vector<std::string_view>& allowed) const {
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

Section Section::sub(std::string_view k) const {
  const toml::node* n = node(k);
  if (n && !n->is_table()) fail_value(n, key(k), "a table");
  return Section(file_, n ? n->as_table() : nullptr, n ? n : anchor_, key(k));
}

double Section::number(std::string_view k, double fallback, const Range& range) const {
  const toml::node* n = node(k);
  return n ? to_number(n, key(k), range) : fallback;
}

double Section::required_number(std::string_view k, const std::string& why, const Range& range) const {
  const toml::node* n = node(k);
  if (!n) fail_missing(k, why);
  return to_number(n, key(k), range);
}

double Section::to_number(const toml::node* n, const std::string& key, const Range& range) const {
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

int Section::integer(std::string_view k, int fallback, long long lo, long long hi) const {
  const toml::node* n = node(k);
  return n ? to_integer(n, key(k), lo, hi) : fallback;
}

int Section::to_integer(const toml::node* n, const std::string& key, long long lo, long long hi) const {
  auto i = n->as_integer();
  if (!i) fail_value(n, key, "an integer");
  if (i->get() < lo || i->get() > hi) fail_value(n, key, int_range_text(lo, hi));
  return static_cast<int>(i->get());
}

bool Section::boolean(std::string_view k, bool fallback) const {
  const toml::node* n = node(k);
  if (!n) return fallback;
  if (!n->is_boolean()) fail_value(n, key(k), "true or false");
  return n->as_boolean()->get();
}

std::string Section::string(std::string_view k, std::string fallback, bool non_empty) const {
  const toml::node* n = node(k);
  if (!n) return fallback;
  return to_string(n, key(k), non_empty);
}

std::string Section::required_string(std::string_view k, const std::string& why) const {
  const toml::node* n = node(k);
  if (!n) fail_missing(k, why);
  return to_string(n, key(k), true);
}

std::string Section::to_string(const toml::node* n, const std::string& key, bool non_empty) const {
  if (!n->is_string()) fail_value(n, key, "a string");
  std::string s = n->as_string()->get();
  if (non_empty && s.empty()) fail_value(n, key, "a non-empty string");
  return s;
}

std::string Section::choice(std::string_view k, std::string fallback,
                            const std::vector<std::string_view>& options) const {
  const toml::node* n = node(k);
  return n ? to_choice(n, key(k), options) : fallback;
}

std::string Section::to_choice(const toml::node* n, const std::string& key,
                               const std::vector<std::string_view>& options) const {
  if (!n->is_string() || std::find(options.begin(), options.end(), n->as_string()->get()) == options.end())
    fail_value(n, key, options_text(options));
  return n->as_string()->get();
}

const toml::array* Section::array(std::string_view k, const std::string& requirement) const {
  const toml::node* n = node(k);
  if (n && !n->is_array()) fail_value(n, key(k), requirement);
  return n ? n->as_array() : nullptr;
}

std::vector<std::string> Section::choices(std::string_view k, std::vector<std::string> fallback,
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

}  // namespace whirl::toml_reader
