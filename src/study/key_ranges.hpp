// The physical range of every numeric study key whirl checks on its own (the model's and the controllers'
// keys are checked by the model, src/model/params.hpp): one table, from which the study loader takes each
// key's range and the tests generate a case per bound (the bound accepted, one step past it refused). Also
// the range of the command-line options that mirror a key (--jobs).
#pragma once

#include <span>
#include <string_view>

#include "study/toml_reader.hpp"

namespace whirl {

struct KeyRange {
  std::string_view key;  // the dotted study key
  toml_reader::Range range;
  bool integer = false;
  bool coupled = false;  // also bounded by another key (sweep.from < sweep.to): a bound may be refused anyway
  std::string_view why;  // the physical reason, in words
};

std::span<const KeyRange> numeric_key_ranges();

// The range of `key`; a key the table lacks is a programming error (checked).
const KeyRange& key_range(std::string_view key);

}  // namespace whirl
