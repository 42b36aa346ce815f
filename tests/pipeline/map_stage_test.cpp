#include "pipeline/map_stage.hpp"
#include "report/onset_attribution.hpp"
#include "study/map_study.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include <unistd.h>

#include <memory>

namespace whirl {
namespace {

const std::filesystem::path quick = std::filesystem::path(WHIRL_SOURCE_DIR) / "reports" / "quick.toml";

TEST(MapStage, ChainsAreCachedAndReadBackBitForBit) {
  const Study study = load_study(quick);
  const std::vector<MapSpec> maps = study_maps(study);
  ASSERT_EQ(maps.size(), 2u);  // quick.toml: P2 and P1 of tvs
  const auto dir = std::filesystem::temp_directory_path() / ("whirl-map-cache-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  MapStageCount first, second;
  const auto computed = run_map_stage(study, maps, 2, ResultCache(dir), first);
  const auto cached = run_map_stage(study, maps, 2, ResultCache(dir), second);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(first.cached, 0);
  EXPECT_EQ(first.total, 6);
  EXPECT_EQ(second.cached, 6);
  for (std::size_t m = 0; m < maps.size(); ++m)
    for (std::size_t i = 0; i < computed[m].chains.size(); ++i)
      EXPECT_EQ(encode_map_chain(computed[m].chains[i]), encode_map_chain(cached[m].chains[i]));
  EXPECT_FALSE(computed[0].mathieu_unstable.empty());   // a TVS map carries its Mathieu cells
  EXPECT_EQ(computed[1].natural_frequency.size(), 3u);  // a P1 map its natural frequency
  ASSERT_TRUE(computed[0].study_value);
  EXPECT_EQ(*computed[0].study_value, 0.05);
}

TEST(MapStage, AttributionPairsTheP2MapWithTheP1MapStepFromPdToTvs) {
  const Study study = load_study(quick);
  const auto results =
      run_map_stage(study, study_maps(study), 2, ResultCache(std::nullopt), *std::make_unique<MapStageCount>());
  const auto a = attribute_from_maps(study, results);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->modulation_map, 0u);
  EXPECT_EQ(a->mean_map, 1u);
  // The steps: P1 − p = 1.8 − 1.255 from PD to TVS, and TVS's P2 = 0.05. The quick study's P1 map covers
  // 1.5–1.9 only, so PD's p lies outside it: the step is not extrapolated, no shift is stated.
  EXPECT_NEAR(a->result.mean_step, 0.545, 1e-12);
  EXPECT_DOUBLE_EQ(a->result.mean_from, 1.255);
  EXPECT_FALSE(a->result.steps_inside);
  EXPECT_TRUE(std::isnan(a->result.mean_shift));
  EXPECT_FALSE(a->result.sentence.empty());
}

// The figure's reference line is the study's own value of the mapped key, for every key that has one.
TEST(MapStage, TheStudysValueIsReadForGainsModelKeysAndTheSaturationCurrent) {
  const Study study = load_study(quick);
  const auto value = [&](const std::string& controller, const std::string& param) {
    return study_value_of(study, build_map(study, {controller, param, "0.5:0.9:2", std::nullopt, quick.string()}));
  };
  EXPECT_EQ(value("tvs", "controller.tvs.P1=1.6:2.0:2"), study.find_controller("tvs")->gains.P1);
  EXPECT_EQ(value("pd", "controller.pd.d=0.03:0.06:2"), study.find_controller("pd")->gains.d);
  EXPECT_EQ(value("pd", "model.U=0.1:0.3:2"), study.rotor.U);
  EXPECT_EQ(value("pd", "model.saturation.i_max=2:3:2"), study.rotor.saturation.i_max);
  EXPECT_FALSE(value("pd", "simulation.transient_periods=100:300:2"));  // a numerical setting: no line
}

// A cache entry is a chain's inputs, not its place: a second map that holds the same rows at other places
// reads them back under its own indices and values.
TEST(MapStage, ACachedChainTakesItsPlaceInTheMapThatReadsIt) {
  const Study study = load_study(quick);
  const auto map = [&](const std::string& param) {
    return build_map(study, {"tvs", param, "0.5:0.7:3", std::vector<Direction>{Direction::up}, quick.string()});
  };
  const auto dir = std::filesystem::temp_directory_path() / ("whirl-map-place-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  MapStageCount first, second;
  run_map_stage(study, {map("controller.tvs.P2=0:0.1:3")}, 2, ResultCache(dir), first);
  const auto later = run_map_stage(study, {map("controller.tvs.P2=0.05:0.1:2")}, 2, ResultCache(dir), second);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(second.cached, 2);  // rows 1 and 2 of the first map
  ASSERT_EQ(later[0].chains.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(later[0].chains[i].index, i);
  EXPECT_EQ(later[0].chains[0].value, 0.05);
}

}  // namespace
}  // namespace whirl
