// Every numeric study key of the model, the controllers and the simulation changes a sweep chain's cache key
// (pipeline/cache.hpp, from the visitors of pipeline/cache_fields.hpp) when it changes: a key the schema adds
// that affects results but does not reach the cache key fails here. Keys that change only what is shown, not
// a chain's numbers, are named below with the reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "pipeline/cache.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"
#include "study/study_schema.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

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

// Keys of these tables that do not enter a chain's inputs, and why.
const std::map<std::string, std::string> not_chain_inputs = {
    {"simulation.section_points", "the detail speeds' count; a sweep chain records sweep.section_points"},
    {"simulation.samples_per_period", "time series of the detail speeds; a chain keeps none"},
};

// A valid value different from the key's default (or the study's value for a required gain).
std::string other_value(const StudyKey& k) {
  if (k.key == "controller.NAME.p") return "1.3";
  if (k.key == "controller.NAME.P1") return "1.9";
  if (k.key == "controller.NAME.P2") return "0.06";
  if (k.key == "controller.NAME.d") return "0.05";
  const double v = std::isnan(k.value) ? 0.0 : k.value;
  if (k.type == KeyType::integer) return std::to_string(static_cast<long long>(v + 1 <= k.range.hi ? v + 1 : v - 1));
  double w = v == 0.0 ? 0.01 : v * 1.5;
  if (!k.range.contains(w)) w = v * 0.5;
  char out[40];
  std::snprintf(out, sizeof out, "%.17g", w);
  std::string text = out;
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string override_of(const StudyKey& k, const std::string& value) {
  const std::string key(k.key);
  if (key.starts_with("simulation.initial_state[")) {
    const int i = key[key.size() - 2] - '0';
    std::string values = "[";
    for (int j = 0; j < 4; ++j) values += (j ? ", " : "") + std::string(j == i ? value : "0.0");
    return "simulation.initial_state=" + values + "]";
  }
  std::string dotted = key;
  if (const std::size_t at = dotted.find("NAME"); at != std::string::npos)
    dotted.replace(at, 4, k.key.ends_with(".p") || k.key.ends_with(".d") ? "pd" : "tvs");
  return dotted + "=" + value;
}

std::string chain_key(const Study& study, const std::string& controller) {
  const ControllerSpec* c = study.find_controller(controller);
  return inputs_json(study.rotor, c->gains, sweep_settings(study, study.sweep.section_points)).dump();
}

TEST(CacheSchema, EveryModelControllerAndSimulationNumberEntersTheChainKey) {
  const fs::path file = fs::temp_directory_path() / ("whirl-cache-schema-" + std::to_string(::getpid()) + ".toml");
  std::ofstream(file) << study_text;
  const Study base = load_study(file);
  int checked = 0;
  for (const StudyKey& k : study_keys()) {
    const std::string key(k.key);
    if (k.type != KeyType::number && k.type != KeyType::integer) continue;
    if (!key.starts_with("model.") && !key.starts_with("controller.") && !key.starts_with("simulation.")) continue;
    if (not_chain_inputs.count(key)) continue;
    std::vector<std::string> overrides{override_of(k, other_value(k))};
    if (key == "model.saturation.i_max") overrides.push_back("model.saturation.enabled=true");
    const Study changed = load_study(file, overrides);
    const std::string controller = key.ends_with(".P1") || key.ends_with(".P2") ? "tvs" : "pd";
    EXPECT_NE(chain_key(changed, controller), chain_key(base, controller)) << overrides.front();
    ++checked;
  }
  fs::remove(file);
  EXPECT_GE(checked, 20);
}

}  // namespace
}  // namespace whirl
