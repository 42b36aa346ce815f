#include "output/map_output.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../synthetic_map.hpp"

namespace whirl {
namespace {

TEST(MapOutput, CsvHasOneRowPerSpeedWithTheDocumentedColumns) {
  const MapResult map = linear_map("controller.tvs.P2", {0.0, 0.05}, 0.7, 0.0);
  EXPECT_EQ(map_csv(map),
            "param,omega,direction,class,period,max_radius\n"
            "0,0.5,up,period-1,1,0.25\n0,0.6,up,struck-stator,,1\n"
            "0.05,0.5,up,period-1,1,0.25\n0.05,0.6,up,struck-stator,,1\n");
}

TEST(MapOutput, JsonCarriesTheOnsetCurveAndStruckBandsPerDirection) {
  const nlohmann::json j = map_json(linear_map("controller.tvs.P2", {0.0, 0.1}, 0.7, 0.5));
  EXPECT_EQ(j["key"], "controller.tvs.P2");
  ASSERT_EQ(j["onset"]["up"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["onset"]["up"][1]["onset"]["omega"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j["struck"]["up"][0]["bands"][0][0].get<double>(), 0.6);
  EXPECT_NEAR(j["slope"]["up"]["slope"].get<double>(), 0.5, 1e-12);
}

TEST(MapOutput, RegimeMapInputHoldsRowsTimesSpeedsCells) {
  const RegimeMapInput in = regime_map_input(linear_map("model.U", {0.1, 0.2, 0.3}, 0.7, 0.0), {});
  EXPECT_EQ(in.response_class.size(), 6u);
  EXPECT_EQ(in.response_class[1].label(), "struck-stator");
  EXPECT_EQ(in.param_label, "U");
  ASSERT_EQ(in.onsets.size(), 1u);
  EXPECT_EQ(in.onsets[0].onset.size(), 3u);
}

}  // namespace
}  // namespace whirl
