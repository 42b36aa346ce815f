// Generated from the one range table (study/key_ranges.hpp): every numeric key is fed each finite bound and
// one step past it (the next integer, or the adjacent double): a closed bound is accepted and the step past
// refused naming the key; an open bound is refused and the adjacent double inside accepted.
#include "study/key_ranges.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "study_file.hpp"

namespace whirl {
namespace {

class KeyRanges : public test::StudyFileTest {};

const char* study_text = R"([controller.pd]
kind = "pd"
p = 1.255
d = 0.045
)";

std::string number_text(double v, bool integer) {
  if (integer) return std::to_string(static_cast<long long>(v));
  char out[40];
  std::snprintf(out, sizeof out, "%.17g", v);
  std::string text = out;
  if (text.find_first_of(".e") == std::string::npos) text += ".0";  // a TOML float
  return text;
}

// The --set override that gives `key` the value `v`.
std::string override_of(const KeyRange& r, double v) {
  const std::string value = number_text(v, r.integer);
  if (r.key == "simulation.initial_state.velocity") return "simulation.initial_state=[0.1, 0.0, " + value + ", 0.0]";
  return std::string(r.key) + "=" + value;
}

TEST_F(KeyRanges, EveryKeyTakesItsBoundsAndRefusesOneStepPast) {
  int cases = 0;
  for (const KeyRange& r : numeric_key_ranges()) {
    const std::string shown =
        r.key == "simulation.initial_state.velocity" ? "simulation.initial_state[2]" : std::string(r.key);
    for (const bool low : {true, false}) {
      const double bound = low ? r.range.lo : r.range.hi;
      if (!std::isfinite(bound)) continue;
      const bool open = low ? r.range.lo_open : r.range.hi_open;
      const double outward = low ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
      const double inward = -outward;
      const double past = r.integer ? bound + (low ? -1.0 : 1.0) : std::nextafter(bound, outward);
      const double refused = open ? bound : past;
      const double accepted = open ? (r.integer ? bound + (low ? 1.0 : -1.0) : std::nextafter(bound, inward)) : bound;
      const std::string no = error_of(study_text, {override_of(r, refused)});
      EXPECT_NE(no.find(shown + " must be"), std::string::npos) << override_of(r, refused) << " gave: " << no;
      if (!r.coupled) {
        EXPECT_EQ(error_of(study_text, {override_of(r, accepted)}), "no error") << override_of(r, accepted);
      }
      cases += 2;
    }
  }
  EXPECT_GE(cases, 100);  // every table row has at least one finite bound
}

TEST(KeyRangeTable, NamesEachKeyOnceAndStatesWhy) {
  for (std::size_t i = 0; i < numeric_key_ranges().size(); ++i) {
    const KeyRange& r = numeric_key_ranges()[i];
    EXPECT_FALSE(r.why.empty()) << r.key;
    EXPECT_TRUE(r.range.lo < r.range.hi) << r.key;
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(numeric_key_ranges()[j].key, r.key);
  }
}

}  // namespace
}  // namespace whirl
