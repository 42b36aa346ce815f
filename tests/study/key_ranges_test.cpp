// Generated from the study-key schema (study/study_schema.hpp): every number and integer key with a finite
// bound is fed that bound and one step past it (the next integer, or the adjacent double): a closed bound is
// accepted and the step past refused naming the key; an open bound is refused and the adjacent double inside
// accepted (a coupled key's accepted side may be refused by the key it is coupled to, so only its refusal is
// asserted). Each key is set by a `--set` override, or by a table appended to the study for keys inside
// arrays of tables; a key with a bound and no way to set it here fails the test, so a new key gets a case.
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "study/study_schema.hpp"
#include "study_file.hpp"

namespace whirl {
namespace {

class KeyRanges : public test::StudyFileTest {};

const char* study_text = R"([controller.pd]
kind = "pd"
p = 1.255
d = 0.045

[controller.tvs]
kind = "tvs"
P1 = 1.8
P2 = 0.05
d = 0.045
)";

std::string value_text(double v, bool integer) {
  if (integer) return std::to_string(static_cast<long long>(v));
  char out[40];
  std::snprintf(out, sizeof out, "%.17g", v);
  std::string text = out;
  if (text.find_first_of(".en") == std::string::npos) text += ".0";  // a TOML float
  return text;
}

// How a case sets one key: text appended to the study, overrides, and the key the error names.
struct Setting {
  std::string text;
  std::vector<std::string> overrides;
  std::string shown;
};

std::string replace(std::string s, std::string_view from, std::string_view to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

const char* units_table = "[units]\ng0 = 5e-4\nm = 2.0\ni_b = 1.0\nomega_n = 400.0\n";

// The setting that gives `key` the value text `v`; nullopt for a key this test cannot set.
std::optional<Setting> setting_of(std::string_view key, const std::string& v) {
  const std::string k(key);
  const auto set = [&](const std::string& dotted, std::vector<std::string> extra = {}) {
    extra.push_back(dotted + "=" + v);
    return Setting{"", extra, dotted};
  };
  const auto array = [&](const std::string& dotted, const std::string& values, const std::string& shown) {
    return Setting{"", {dotted + "=" + replace(values, "V", v)}, shown};
  };
  const auto table = [&](const std::string& text, const std::string& shown) {
    return Setting{replace(text, "V", v), {}, shown};
  };
  if (k.starts_with("simulation.initial_state[")) {
    const int i = k[k.size() - 2] - '0';
    std::string values = "[";
    for (int j = 0; j < 4; ++j) values += (j ? ", " : "") + std::string(j == i ? "V" : "0.0");
    return array("simulation.initial_state", values + "]", k);
  }
  if (k == "figures.size[0]") return array("figures.size", "[V, 300]", k);
  if (k == "figures.size[1]") return array("figures.size", "[400, V]", k);
  if (k == "stability.mathieu_grid[0]") return array("stability.mathieu_grid", "[V, 60]", k);
  if (k == "stability.mathieu_grid[1]") return array("stability.mathieu_grid", "[160, V]", k);
  if (k == "detail.speeds[]") return array("detail.speeds", "[V]", "detail.speeds[0]");
  if (k == "attractors.speeds[]") return array("attractors.speeds", "[V]", "attractors.speeds[0]");
  if (k == "figures.windows[][]") return array("figures.windows", "[[V, 1.9]]", "figures.windows[0][0]");
  if (k == "standards.vibration_zones[]")
    return array("standards.vibration_zones", "[V, 1e300, 1.5e300]", "standards.vibration_zones[0]");
  if (k == "standards.sensitivity_zones[]")
    return array("standards.sensitivity_zones", "[V, 1e300, 1.5e300]", "standards.sensitivity_zones[0]");
  if (k == "model.saturation.i_max") return set(k, {"model.saturation.enabled=true"});
  if (k == "controller.NAME.p" || k == "controller.NAME.d") return set(replace(k, "NAME", "pd"));
  if (k.starts_with("controller.NAME.")) return set(replace(k, "NAME", "tvs"));
  if (k == "paper.onset.NAME") return set("paper.onset.pd");
  if (k.starts_with("drop.") && k != "drop.W") return set(k, {"drop.W=0.1"});
  if (k.starts_with("units.")) {
    std::string text = units_table;
    const std::string name = k.substr(6);
    if (name == "Km")
      text = replace(text, "omega_n = 400.0", "Km = V");
    else
      text = replace(text, name + " = ", name + " = V #");
    return table(text, k);
  }
  if (k.starts_with("runup[].")) {
    const std::string name = k.substr(8);
    std::string text = "[[runup]]\ncontroller = \"pd\"\nfrom = 0.5\nto = 0.7\nrates = [1.0]\n";
    if (name == "rates[]") return table(replace(text, "rates = [1.0]", "rates = [V]"), "runup[0].rates[0]");
    if (name == "rates_rpm_per_s[]")
      return table(std::string(units_table) + replace(text, "rates = [1.0]", "rates_rpm_per_s = [V]"),
                   "runup[0].rates_rpm_per_s[0]");
    if (name == "from" || name == "to")
      text = replace(text, name + " = 0.", name + " = V #");
    else
      text += name + " = V\n";
    return table(text, "runup[0]." + name);
  }
  if (k == "paper.intervals[].from")
    return table("[[paper.intervals]]\ncontroller = \"pd\"\nfrom = V\nto = 1.5\nclass = \"synchronous\"\n",
                 "paper.intervals[0].from");
  if (k == "paper.intervals[].to")
    return table("[[paper.intervals]]\ncontroller = \"pd\"\nfrom = 0.0\nto = V\nclass = \"synchronous\"\n",
                 "paper.intervals[0].to");
  if (k == "paper.figures[].omega")
    return table("[[paper.figures]]\nnumber = \"1\"\nshows = \"orbit\"\ncontroller = \"pd\"\nomega = V\n",
                 "paper.figures[0].omega");
  if (k.find_first_of("[N") != std::string::npos) return std::nullopt;
  return set(k);
}

TEST_F(KeyRanges, EveryKeyTakesItsBoundsAndRefusesOneStepPast) {
  int cases = 0;
  for (const StudyKey& r : study_keys()) {
    if (r.type != KeyType::number && r.type != KeyType::integer) continue;
    const bool integer = r.type == KeyType::integer;
    for (const bool low : {true, false}) {
      const double bound = low ? r.range.lo : r.range.hi;
      if (!std::isfinite(bound)) continue;
      const bool open = low ? r.range.lo_open : r.range.hi_open;
      const double outward = low ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
      const double inward = -outward;
      const double past = integer ? bound + (low ? -1.0 : 1.0) : std::nextafter(bound, outward);
      const double refused = open ? bound : past;
      const double accepted = open ? (integer ? bound + (low ? 1.0 : -1.0) : std::nextafter(bound, inward)) : bound;
      const std::optional<Setting> no = setting_of(r.key, value_text(refused, integer));
      ASSERT_TRUE(no) << r.key << " has a bound and no way to set it in this test: add one to setting_of";
      const std::string refusal = error_of(study_text + ("\n" + no->text), no->overrides);
      EXPECT_NE(refusal.find(no->shown + " must be"), std::string::npos)
          << r.key << " = " << value_text(refused, integer) << " gave: " << refusal;
      if (!r.coupled) {
        const Setting yes = *setting_of(r.key, value_text(accepted, integer));
        EXPECT_EQ(error_of(study_text + ("\n" + yes.text), yes.overrides), "no error")
            << r.key << " = " << value_text(accepted, integer);
      }
      cases += 2;
    }
  }
  EXPECT_GE(cases, 150);
}

TEST(KeyRangeTable, OptionsTakeTheirBoundsAndRefuseOneStepPast) {
  int cases = 0;
  for (const StudyKey& r : option_keys()) {
    const bool integer = r.type == KeyType::integer;
    for (const bool low : {true, false}) {
      const double bound = low ? r.range.lo : r.range.hi;
      if (!std::isfinite(bound)) continue;
      const bool open = low ? r.range.lo_open : r.range.hi_open;
      const double outward = low ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
      const double past = integer ? bound + (low ? -1.0 : 1.0) : std::nextafter(bound, outward);
      const double inside = integer ? bound + (low ? 1.0 : -1.0) : std::nextafter(bound, -outward);
      const std::optional<std::string> problem = option_problem(r.key, open ? bound : past);
      ASSERT_TRUE(problem) << r.key;
      EXPECT_TRUE(problem->starts_with(std::string(r.key) + " must be")) << *problem;
      EXPECT_FALSE(option_problem(r.key, open ? inside : bound)) << r.key;
      cases += 2;
    }
  }
  EXPECT_EQ(option_problem("--jobs", 2.5).value_or(""), "--jobs must be an integer in [0, 1024] (got 2.5)");
  EXPECT_GE(cases, 10);
}

TEST(KeyRangeTable, NamesEachKeyOnceAndDocumentsIt) {
  const auto keys = study_keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const StudyKey& k = keys[i];
    EXPECT_FALSE(k.doc.empty()) << k.key;
    EXPECT_TRUE(k.range.lo < k.range.hi) << k.key;
    if (k.type == KeyType::choice || k.type == KeyType::choices) {
      EXPECT_TRUE(!k.choices.empty() || k.key == "figures.include") << k.key;
    }
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(keys[j].key, k.key);
  }
}

TEST(KeyRangeTable, NamesTheSchemaKeyOfWhatTheReaderReads) {
  EXPECT_EQ(schema_name("controller.pd-mean.p"), "controller.NAME.p");
  EXPECT_EQ(schema_name("runup[2].rates[0]"), "runup[].rates[]");
  EXPECT_EQ(schema_name("simulation.initial_state[2]"), "simulation.initial_state[2]");
  EXPECT_EQ(schema_name("figures.windows[1][0]"), "figures.windows[][]");
  EXPECT_EQ(schema_name("paper.onset.tvs"), "paper.onset.NAME");
  EXPECT_EQ(find_study_key("simulation.no_such_key"), nullptr);
  const std::vector<std::string_view> drop = schema_children("drop");
  EXPECT_EQ(drop.size(), 8u);
  EXPECT_EQ(schema_children("runup[]").size(), 7u);
}

}  // namespace
}  // namespace whirl
