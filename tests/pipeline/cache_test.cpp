#include "pipeline/cache.hpp"
#include "pipeline/cache_fields.hpp"

#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

namespace whirl {
namespace {

namespace fs = std::filesystem;

std::string key_for(const RotorParams& rotor, const ControllerGains& gains, const SweepSettings& settings,
                    double Omega) {
  return ResultCache::key_of({{"inputs", inputs_json(rotor, gains, settings)}, {"omega", Omega}});
}

TEST(ResultCache, EveryInputThatChangesResultsChangesTheKey) {
  const RotorParams rotor;
  const ControllerGains gains;
  const SweepSettings settings;
  const std::string base = key_for(rotor, gains, settings, 0.5);
  EXPECT_EQ(base, key_for(rotor, gains, settings, 0.5));
  RotorParams other_rotor = rotor;
  other_rotor.Kc = 0.2000000001;
  EXPECT_NE(base, key_for(other_rotor, gains, settings, 0.5));
  ControllerGains other_gains = gains;
  other_gains.d = 0.046;
  EXPECT_NE(base, key_for(rotor, other_gains, settings, 0.5));
  SweepSettings tighter = settings;
  tighter.simulation.solver.rtol = 1e-10;
  EXPECT_NE(base, key_for(rotor, gains, tighter, 0.5));
  SweepSettings more_points = settings;
  more_points.simulation.section_points += 1;
  EXPECT_NE(base, key_for(rotor, gains, more_points, 0.5));
  SweepSettings other_start = settings;
  other_start.simulation.initial_state[2] = 1e-12;
  EXPECT_NE(base, key_for(rotor, gains, other_start, 0.5));
  EXPECT_NE(base, key_for(rotor, gains, settings, std::nextafter(0.5, 1.0)));
}

// Every leaf field below `value` (a state counts as its four components), depth first in declaration order,
// handed to on_leaf(path, field) as a mutable reference.
template <class T, class OnLeaf>
void visit_leaves(T& value, const std::string& path, OnLeaf& on_leaf) {
  if constexpr (visited_struct<T>) {
    for_each_field(value, [&](const char* name, auto& field) { visit_leaves(field, path + "." + name, on_leaf); });
  } else if constexpr (std::is_same_v<T, State>) {
    for (int i = 0; i < 4; ++i) on_leaf(path + "[" + std::to_string(i) + "]", value[i]);
  } else {
    on_leaf(path, value);
  }
}

// The smallest change of a leaf: the next double, the other flag, the next integer or enumerator.
template <class T>
void nudge(T& v) {
  if constexpr (std::is_same_v<T, bool>)
    v = !v;
  else if constexpr (std::is_enum_v<T>)
    v = static_cast<T>(static_cast<int>(v) + 1);
  else if constexpr (std::is_floating_point_v<T>)
    v = std::nextafter(v, std::numeric_limits<T>::infinity());
  else
    v += 1;
}

struct KeyInputs {
  RotorParams rotor;
  ControllerGains gains;
  SweepSettings settings;
  std::string key() const { return key_for(rotor, gains, settings, 0.5); }
};

// Nudge leaf number `target` of the inputs (counting across rotor, gains and settings); returns its path and
// counts the leaves in `leaves`.
std::string nudge_leaf(KeyInputs& in, int target, int& leaves) {
  std::string hit;
  leaves = 0;
  auto on_leaf = [&](const std::string& path, auto& field) {
    if (leaves++ == target) {
      nudge(field);
      hit = path;
    }
  };
  visit_leaves(in.rotor, "rotor", on_leaf);
  visit_leaves(in.gains, "gains", on_leaf);
  visit_leaves(in.settings, "settings", on_leaf);
  return hit;
}

// The census settings enter a census entry's key field by field (pipeline/runs.cpp keys it with census_key_json).
TEST(ResultCache, EveryCensusSettingChangesTheCensusKey) {
  const CensusSettings base;
  const std::string base_key = ResultCache::key_of(census_key_json(base));
  int leaves = 0;
  std::set<std::string> keys{base_key};
  for (int target = 0;; ++target) {
    CensusSettings probe;
    int count = 0;
    std::string hit;
    auto on_leaf = [&](const std::string& path, auto& field) {
      if (count++ == target) nudge(field), hit = path;
    };
    visit_leaves(probe, "census", on_leaf);
    leaves = count;
    if (target >= count) break;
    EXPECT_TRUE(keys.insert(ResultCache::key_of(census_key_json(probe))).second) << hit << " does not enter the key";
  }
  EXPECT_EQ(leaves, 9);
  EXPECT_EQ(census_key_json(base)["batch"], CensusSettings::batch);
}

// A run-up's and a drop's settings enter their entries' keys field by field (pipeline/transient_stage.cpp keys
// them with transient_key_json), the settle's sweep settings included.
template <class Settings>
int transient_key_leaves() {
  const std::string base_key = ResultCache::key_of(transient_key_json(Settings{}));
  std::set<std::string> keys{base_key};
  for (int target = 0;; ++target) {
    Settings probe;
    int count = 0;
    std::string hit;
    auto on_leaf = [&](const std::string& path, auto& field) {
      if (count++ == target) nudge(field), hit = path;
    };
    visit_leaves(probe, "transient", on_leaf);
    if (target >= count) return count;
    EXPECT_TRUE(keys.insert(ResultCache::key_of(transient_key_json(probe))).second) << hit << " does not enter the key";
  }
}

TEST(ResultCache, EveryRunupAndDropSettingChangesItsKey) {
  int sweep_leaves = 0;
  {
    SweepSettings probe;
    auto count = [&](const std::string&, auto&) { ++sweep_leaves; };
    visit_leaves(probe, "sweep", count);
  }
  EXPECT_EQ(transient_key_leaves<RunupSettings>(), sweep_leaves + 5);  // + samples, branch ×2, history, spectrogram
  EXPECT_EQ(transient_key_leaves<DropSettings>(), sweep_leaves + 8);
}

TEST(ResultCache, TheKeyChangesWhenAnyOneInputFieldChangesByItsSmallestStep) {
  const KeyInputs base;
  const std::string base_key = base.key();
  int leaves = 0;
  KeyInputs probe;
  nudge_leaf(probe, -1, leaves);
  // 8 rotor (6 + saturation's 2), 5 gains, 33 settings: simulation 18 (a 4-component initial state, 7 numbers,
  // the solver's 7), classify 11 (4, shooting 3, Lyapunov 4), and start, keep_series, continue_periodic,
  // continuation_pairs. A struct that gains a field fails to compile in cache_fields.hpp until it is visited.
  ASSERT_EQ(leaves, 46);
  std::set<std::string> keys{base_key}, paths;
  for (int target = 0; target < leaves; ++target) {
    KeyInputs in;
    int count = 0;
    const std::string path = nudge_leaf(in, target, count);
    paths.insert(path);
    const std::string key = in.key();
    EXPECT_NE(key, base_key) << path << " does not enter the cache key";
    EXPECT_TRUE(keys.insert(key).second) << path << " collides with another field's key";
  }
  EXPECT_EQ(paths.size(), 46u) << "every leaf has its own name";
  EXPECT_TRUE(paths.count("settings.classify.lyapunov.max_periods")) << "a longer average can change a class";
  EXPECT_TRUE(paths.count("settings.simulation.solver.step_budget")) << "a smaller budget can make a speed unresolved";
  EXPECT_TRUE(paths.count("settings.continue_periodic")) << "the periodic-continuation shortcut changes results";
  EXPECT_TRUE(paths.count("settings.simulation.solver.locate_events"));
  EXPECT_TRUE(paths.count("rotor.saturation.i_max"));
  EXPECT_EQ(base_key, KeyInputs{}.key()) << "the same inputs give the same key";
}

TEST(ResultCache, FieldCountSeesEveryMemberOfAnAggregate) {
  struct Three {
    int a;
    double b;
    State c;
  };
  static_assert(field_count<Three> == 3);
  static_assert(field_count<Saturation> == 2);
  static_assert(field_count<SweepSettings> == 6);
  SUCCEED();
}

TEST(ResultCache, RoundTripsASpeedExactly) {
  SweepSettings settings;
  settings.simulation.section_points = 8;
  settings.keep_series = true;
  const SpeedResult speed = analyse_speed(RotorParams{}, ControllerGains{}, 0.475, State::Zero(), settings);
  const fs::path dir = fs::temp_directory_path() / ("whirl-cache-test-" + std::to_string(getpid()));
  const ResultCache cache(dir);
  cache.store("k", speed_to_cache(speed));
  const auto loaded = cache.load_as("k", speed_from_cache);
  ASSERT_TRUE(loaded.has_value());
  const SpeedResult& back = *loaded;
  EXPECT_EQ(back.classification.response, speed.classification.response);
  ASSERT_EQ(back.section.size(), speed.section.size());
  for (std::size_t k = 0; k < speed.section.size(); ++k)
    EXPECT_TRUE((back.section[k].array() == speed.section[k].array()).all());
  ASSERT_EQ(back.series.size(), speed.series.size());
  EXPECT_TRUE((back.series.back().array() == speed.series.back().array()).all());
  EXPECT_EQ(back.classification.orbit.multipliers, speed.classification.orbit.multipliers);
  EXPECT_EQ(back.final_state, speed.final_state);
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_FALSE(ResultCache(std::nullopt).load("k").has_value());  // --no-cache never hits
  fs::remove_all(dir);
}

// Every way an entry can lie is caught on read: the entry is discarded (deleted) and counted, never served.
TEST(ResultCache, DiscardsFlippedSwappedTruncatedAndMisshapenEntries) {
  const fs::path dir = fs::temp_directory_path() / ("whirl-cache-lies-" + std::to_string(getpid()));
  fs::remove_all(dir);
  const ResultCache cache(dir);
  const nlohmann::json value = {{"x", 0.25}, {"list", {1.5, 2.5, 3.5}}};
  const auto entry = [&](const std::string& key) { return dir / (key + ".cbor"); };
  const auto bytes_of = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const auto put = [](const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; };
  for (const char* key : {"a", "b", "c", "d"}) cache.store(key, value);
  ASSERT_EQ(cache.load("a"), value);

  std::string flipped = bytes_of(entry("a"));
  // The envelope's keys are sorted (checksum, key, payload): the last byte is the payload's, of 3.5.
  flipped.back() = static_cast<char>(flipped.back() ^ 0x01);
  ASSERT_NE(flipped, bytes_of(entry("a")));
  put(entry("a"), flipped);
  EXPECT_FALSE(cache.load("a").has_value());
  EXPECT_FALSE(fs::exists(entry("a")));  // discarded: the next store recomputes it

  fs::rename(entry("b"), entry("swap"));  // b's bytes filed under c's name and the other way round
  fs::rename(entry("c"), entry("b"));
  fs::rename(entry("swap"), entry("c"));
  EXPECT_FALSE(cache.load("b").has_value());
  EXPECT_FALSE(cache.load("c").has_value());

  put(entry("d"), bytes_of(entry("d")).substr(0, 10));
  EXPECT_FALSE(cache.load("d").has_value());

  cache.store("e", nlohmann::json(5));  // a well-formed entry the decoder cannot read
  EXPECT_FALSE(cache.load_as("e", speed_from_cache).has_value());
  EXPECT_EQ(cache.discarded(), 5);
  EXPECT_EQ(cache.hits(), 0);
  EXPECT_NE(cache.first_discard_reason().find("checksum"), std::string::npos) << cache.first_discard_reason();
  fs::remove_all(dir);
}

// An entry whose envelope and checksum are right but whose payload is not CBOR (a writer's bug, not corruption)
// is discarded too, saying so. The checksum is FNV-1a (64 bit) of the payload bytes, as lower-case hex.
TEST(ResultCache, DiscardsAnEntryWhosePayloadIsNotCbor) {
  const fs::path dir = fs::temp_directory_path() / ("whirl-cache-payload-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const ResultCache cache(dir);
  const std::vector<std::uint8_t> payload = {0xff, 0xff, 0xff};  // three "break" bytes: no CBOR item
  std::uint64_t hash = 14695981039346656037ull;
  for (const std::uint8_t b : payload) hash = (hash ^ b) * 1099511628211ull;
  char sum[17];
  std::snprintf(sum, sizeof sum, "%016llx", static_cast<unsigned long long>(hash));
  const nlohmann::json envelope = {{"key", "k"}, {"checksum", sum}, {"payload", nlohmann::json::binary(payload)}};
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(envelope);
  std::ofstream(dir / "k.cbor", std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  EXPECT_FALSE(cache.load("k").has_value());
  EXPECT_EQ(cache.discarded(), 1);
  EXPECT_NE(cache.first_discard_reason().find("payload is not CBOR"), std::string::npos)
      << cache.first_discard_reason();
  EXPECT_FALSE(fs::exists(dir / "k.cbor"));
  // The same envelope around a CBOR payload loads.
  cache.store("k", nlohmann::json(0.5));
  EXPECT_EQ(cache.load("k"), nlohmann::json(0.5));
  fs::remove_all(dir);
}

TEST(ResultCache, RemovesTemporariesOfDeadWritersOnly) {
  const fs::path dir = fs::temp_directory_path() / ("whirl-cache-tmp-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path dead = dir / "k.cbor.tmp-99999999-1", live = dir / ("k.cbor.tmp-" + std::to_string(getpid()) + "-1");
  std::ofstream(dead) << "x";
  std::ofstream(live) << "x";
  const ResultCache cache(dir);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace whirl
