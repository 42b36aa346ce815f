#include "report/cache.hpp"

#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

namespace whirl {
namespace {

namespace fs = std::filesystem;

std::string key_for(const RotorParams& rotor, const ControllerGains& gains, const SweepSettings& settings, double Omega) {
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

TEST(ResultCache, RoundTripsASpeedExactly) {
  SweepSettings settings;
  settings.simulation.section_points = 8;
  settings.keep_series = true;
  const SpeedResult speed = analyse_speed(RotorParams{}, ControllerGains{}, 0.475, State::Zero(), settings);
  const fs::path dir = fs::temp_directory_path() / ("whirl-cache-test-" + std::to_string(getpid()));
  const ResultCache cache(dir);
  cache.store("k", speed_to_cache(speed));
  const auto loaded = cache.load("k");
  ASSERT_TRUE(loaded.has_value());
  const SpeedResult back = speed_from_cache(*loaded);
  EXPECT_EQ(back.classification.response, speed.classification.response);
  ASSERT_EQ(back.section.size(), speed.section.size());
  for (std::size_t k = 0; k < speed.section.size(); ++k) EXPECT_TRUE((back.section[k].array() == speed.section[k].array()).all());
  ASSERT_EQ(back.series.size(), speed.series.size());
  EXPECT_TRUE((back.series.back().array() == speed.series.back().array()).all());
  EXPECT_EQ(back.classification.orbit.multipliers, speed.classification.orbit.multipliers);
  EXPECT_EQ(back.final_state, speed.final_state);
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_FALSE(ResultCache(std::nullopt).load("k").has_value());  // --no-cache never hits
  fs::remove_all(dir);
}

}  // namespace
}  // namespace whirl
