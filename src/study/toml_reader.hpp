// Reading TOML with positions: a checked view of one table (Section) that converts and range-checks
// values and reports every bad one as a StudyError at its `file:line:column` (or at the `--set` override
// that put it there). Used by the study schema (study.cpp) and the override parser (overrides.cpp) only.
#pragma once

#include <toml++/toml.h>

#include <climits>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "base/strings.hpp"
#include "study/study_error.hpp"

namespace whirl::toml_reader {

// Values set by an override carry "--set KEY=VALUE" as their source path.
inline constexpr std::string_view override_prefix = "--set ";

inline constexpr double inf = std::numeric_limits<double>::infinity();

std::string quote(std::string_view s);  // "abc" with " and \ escaped

// A node as the user wrote it, compactly: 0, 0.0, "abc", [0.1, 0], true, a table.
std::string format_node(const toml::node& n);

bool has_position(const toml::source_region& r);
// The node itself if it has a source position, else its first descendant that has one (tables that an
// override created have none).
const toml::node* sourced(const toml::node* n);
// `path:line:column`, the override's "--set KEY=VALUE", or `file` when the region has no position.
std::string where(const toml::source_region& r, const std::string& file);
// Sort key for "file order": file positions first, then override-created nodes.
std::tuple<int, unsigned, unsigned> order_of(const toml::source_region& r);

// The node at a dotted key ("controller.pd.p"), or nullptr.
const toml::node* find_path(const toml::table& root, const std::string& dotted);

// toml++ parses nesting recursively: bound lines, nesting and size before it parses (throws StudyError).
void check_toml_shape(const std::string& text, const std::string& file);

// A real interval with the wording the error messages use.
struct Range {
  double lo = -inf, hi = inf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string text() const;  // "> 0", "≥ 1", "in [0.001, 1000]"
};
inline const Range any_real{};
inline Range above(double lo) { return {lo, inf, true, false}; }
inline Range at_least(double lo) { return {lo, inf, false, false}; }

// Reads one TOML table: checks that every key is known, converts and range-checks values, and points every
// error at the value's source position.
class Section {
 public:
  Section(const std::string& file, const toml::table* table, const toml::node* anchor, std::string prefix)
      : file_(file), table_(table), anchor_(anchor), prefix_(std::move(prefix)) {}

  const toml::table* table() const { return table_; }
  const std::string& file() const { return file_; }
  const std::string& prefix() const { return prefix_; }  // the dotted key of this table, "" at the top
  std::string key(std::string_view k) const;             // the dotted study key of k in this table
  const toml::node* node(std::string_view k) const { return table_ ? table_->get(k) : nullptr; }
  bool has(std::string_view k) const { return node(k) != nullptr; }

  [[noreturn]] void fail(const toml::node* at, const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_value(const toml::node* at, const std::string& key, const std::string& requirement) const;
  [[noreturn]] void fail_missing(std::string_view k, const std::string& why) const;

  // Every key must be one of `allowed`; the first unknown one in file order is the error.
  void allow(const std::vector<std::string_view>& allowed) const;

  Section sub(std::string_view k) const;  // a table inside this one (absent: an empty Section)
  // read(Section) for each table of an array of tables ([[k]]), in order, each named k[i]; none when absent.
  template <class Read>
  void for_each_table(std::string_view k, const std::string& requirement, Read read) const {
    const toml::array* a = array(k, requirement);
    if (!a) return;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node* n = a->get(i);
      const std::string item_key = key(k) + "[" + std::to_string(i) + "]";
      if (!n->is_table()) fail_value(n, item_key, "a table");
      read(Section(file_, n->as_table(), n, item_key));
    }
  }

  double number(std::string_view k, double fallback, const Range& range = any_real) const;
  double required_number(std::string_view k, const std::string& why, const Range& range = any_real) const;
  double to_number(const toml::node* n, const std::string& key, const Range& range) const;

  int integer(std::string_view k, int fallback, long long lo, long long hi = INT_MAX) const;
  int to_integer(const toml::node* n, const std::string& key, long long lo, long long hi = INT_MAX) const;

  bool boolean(std::string_view k, bool fallback) const;

  std::string string(std::string_view k, std::string fallback, bool non_empty = false) const;
  std::string required_string(std::string_view k, const std::string& why) const;  // non-empty
  std::string to_string(const toml::node* n, const std::string& key, bool non_empty) const;

  std::string choice(std::string_view k, std::string fallback, const std::vector<std::string_view>& options) const;
  std::string to_choice(const toml::node* n, const std::string& key,
                        const std::vector<std::string_view>& options) const;

  const toml::array* array(std::string_view k, const std::string& requirement) const;
  // A list of distinct strings, each from `options`.
  std::vector<std::string> choices(std::string_view k, std::vector<std::string> fallback,
                                   const std::vector<std::string_view>& options, bool non_empty) const;

 private:
  const std::string& file_;
  const toml::table* table_;  // null when the file has no such table
  const toml::node* anchor_;  // where a missing key is reported: the table, or the nearest one that exists
  std::string prefix_;        // dotted key of this table, "" for the top level
};

}  // namespace whirl::toml_reader
