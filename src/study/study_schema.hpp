// The study-key schema: every key a study file may hold and every numeric command-line option, each with its
// type, physical range, default, unit and one line of documentation. One table, from which the loader takes
// the keys each table allows (study/schema_reader.hpp), the range it checks, the keys a map may vary, the
// study-key reference docs/study.md (tests/study/study_reference.cpp) and a generated bounds test
// (tests/study/key_ranges_test.cpp).
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "study/toml_reader.hpp"

namespace whirl {

enum class KeyType {
  table,    // [name]; its keys are the entries below it
  tables,   // [[name]], an array of tables
  number,   // a real (integers are accepted)
  integer,  // an integer
  boolean,
  string,
  choice,   // one string of `choices`
  choices,  // an array of distinct strings of `choices`
  numbers,  // an array of numbers; its elements are the entry KEY[] (or KEY[0], KEY[1], … when they differ)
  strings,  // an array of strings
};

struct StudyKey {
  // The dotted key. NAME stands for a name the study chooses (controller.NAME.p), [] for any index of an
  // array (runup[].rates[]), [0] for one index whose range differs from the others'.
  std::string_view key;
  KeyType type = KeyType::number;
  toml_reader::Range range{};  // a number's or integer's; integers: closed bounds
  // The default of a number, integer or boolean (0/1) that is a constant: the loader asserts its own default
  // is this one, so the reference cannot drift from the code. NaN: none, or not a constant (see fallback).
  double value = std::numeric_limits<double>::quiet_NaN();
  std::string_view fallback = {};  // the default in words ("the clearance", "required"); "" when `value` says it
  std::string_view unit = {};
  std::string_view choices = {};  // space-separated options of a choice or choices key
  std::string_view doc = {};
  // Also bounded by another key (sweep.from < sweep.to, p > 1 + α/2): a bound of `range` may be refused anyway.
  bool coupled = false;
  // Checked by the model's validate() (src/model/params.cpp), not by the reader: the range is the model's.
  bool model_checked = false;
  bool mappable = false;        // a [[map]] (whirl map --param) may vary it
  std::string_view bound = {};  // the range in words when `range` alone does not say it ("> 1 + α/2")
};

// Every study key, in reference order (tables before their keys).
std::span<const StudyKey> study_keys();
// Every numeric command-line option (--jobs, --starts, …): `key` is the option, `fallback` names the commands.
std::span<const StudyKey> option_keys();

// The schema key of a dotted study key as the reader names it: controller.pd.p → controller.NAME.p,
// runup[2].rates[0] → runup[].rates[] (an exact entry such as simulation.initial_state[2] wins).
std::string schema_name(std::string_view dotted);
// The entry of `dotted` (after schema_name), or null.
const StudyKey* find_study_key(std::string_view dotted);
// The entry of `dotted`; a key the schema lacks is a programming error (checked).
const StudyKey& study_key(std::string_view dotted);
const StudyKey& option_key(std::string_view option);

// The keys a table takes, by its dotted key ("" for the top level, "runup[]", "controller.NAME").
std::vector<std::string_view> schema_children(std::string_view table);
// The options of a choice or choices key.
std::vector<std::string_view> schema_choices(const StudyKey& k);

// The range in words ("in [1, 1024]", "> 1 + α/2"), and why `value` is outside an option's range, if it is.
std::string range_text(const StudyKey& k);
std::optional<std::string> option_problem(std::string_view option, double value);

}  // namespace whirl
