#include "study/map_study.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace whirl {
namespace {

const std::filesystem::path quick = std::filesystem::path(WHIRL_SOURCE_DIR) / "reports" / "quick.toml";

MapRequest request(std::string controller, std::string param) {
  return {std::move(controller), std::move(param), "0.5:0.9:5", std::nullopt, quick.string()};
}

// The StudyError message of build_map, or "" when it succeeds.
std::string refusal(const Study& study, const MapRequest& r) {
  try {
    build_map(study, r);
  } catch (const StudyError& e) {
    return e.what();
  }
  return "";
}

TEST(MapStudy, EachRowIsTheStudyWithTheValueSetAndExactEnds) {
  const Study study = load_study(quick);
  const MapSpec spec = build_map(study, request("tvs", "controller.tvs.P2=0:0.1:3"));
  ASSERT_EQ(spec.rows.size(), 3u);
  EXPECT_EQ(spec.rows[0].value, 0.0);
  EXPECT_EQ(spec.rows[1].value, 0.05);
  EXPECT_EQ(spec.rows[2].value, 0.1);
  for (const MapRow& row : spec.rows) {
    EXPECT_EQ(row.gains.P2, row.value);
    EXPECT_EQ(row.gains.P1, 1.8);  // the rest of the study is unchanged
    EXPECT_EQ(row.rotor.U, 0.2);
  }
  EXPECT_EQ(spec.omegas.size(), 5u);
  EXPECT_EQ(spec.omegas.back(), 0.9);
  EXPECT_EQ(spec.chain_count(), 3u);  // quick.toml sweeps up only
}

TEST(MapStudy, ModelAndIntegerSimulationKeysApplyToEveryRow) {
  const Study study = load_study(quick);
  const MapSpec u = build_map(study, request("pd", "model.U=0.1:0.3:3"));
  EXPECT_EQ(u.rows[2].rotor.U, 0.3);
  const MapSpec t = build_map(study, request("pd", "simulation.transient_periods=100:300:3"));
  EXPECT_EQ(t.rows[1].settings.simulation.transient_periods, 200);
}

TEST(MapStudy, RefusesAGainOfAnotherControllerNamingBoth) {
  const Study study = load_study(quick);
  const std::string why = refusal(study, request("pd", "controller.tvs.P2=0:0.1:3"));
  EXPECT_NE(why.find("controller.tvs.P2 is a key of controller tvs, not of the mapped controller pd"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("quick.toml"), std::string::npos) << why;
}

TEST(MapStudy, RefusesNonNumericAndUnknownKeys) {
  const Study study = load_study(quick);
  for (const char* bad : {"controller.pd.label=0:1:3", "figures.dpi=50:100:3", "title=0:1:3",
                          "model.saturation.enabled=0:1:2", "controller.pd.P2=0:0.1:3"}) {
    const std::string why = refusal(study, request("pd", bad));
    EXPECT_FALSE(why.empty()) << bad;
  }
  EXPECT_NE(refusal(study, request("pd", "controller.pd.label=0:1:3")).find("numeric"), std::string::npos);
}

// The refusal lists the keys a map may vary, and only those (the schema's mappable keys).
TEST(MapStudy, ARefusalListsTheMappableKeysAndNoOthers) {
  const Study study = load_study(quick);
  const std::string why = refusal(study, request("pd", "figures.dpi=50:100:3"));
  EXPECT_NE(why.find("model.U"), std::string::npos) << why;
  EXPECT_NE(why.find("controller.NAME.P2"), std::string::npos) << why;
  EXPECT_EQ(why.find("figures.dpi,"), std::string::npos) << why;
  EXPECT_EQ(why.find("report.name"), std::string::npos) << why;
}

TEST(MapStudy, RefusesAValueTheModelRejectsBeforeAnyComputation) {
  const Study study = load_study(quick);
  // p must exceed 1 + α/2 = 1.075: the row at 0.5 names the key and the value.
  const std::string why = refusal(study, request("pd", "controller.pd.p=0.5:2:4"));
  EXPECT_NE(why.find("controller.pd.p"), std::string::npos) << why;
  EXPECT_NE(why.find("0.5"), std::string::npos) << why;
}

TEST(MapStudy, RefusesMalformedRanges) {
  const Study study = load_study(quick);
  for (const char* bad : {"controller.tvs.P2=0:0.1", "controller.tvs.P2=0:0.1:1", "controller.tvs.P2=0.1:0:3",
                          "controller.tvs.P2=a:b:3", "controller.tvs.P2", "controller.tvs.P2=0:0.1:3x"})
    EXPECT_FALSE(refusal(study, request("tvs", bad)).empty()) << bad;
  MapRequest bad_omega = request("tvs", "controller.tvs.P2=0:0.1:3");
  bad_omega.omega = "0:1:5";
  EXPECT_NE(refusal(study, bad_omega).find("--omega"), std::string::npos);
}

TEST(MapStudy, NaturalFrequencyIsDrawnForStiffnessGainsOnly) {
  const Study study = load_study(quick);
  const MapSpec p = build_map(study, request("pd", "controller.pd.p=1.2:1.8:2"));
  const std::vector<double> w = map_natural_frequency(p);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[1], std::sqrt(1.8 - 1 - 0.075), 1e-15);
  EXPECT_TRUE(map_natural_frequency(build_map(study, request("tvs", "controller.tvs.P2=0:0.1:2"))).empty());
}

// The key is parsed once, where the map is built: its target and field are what every later stage reads
// (the figure's stem, the study's value, the attribution's pairing), never the key text again.
TEST(MapStudy, TheKeyIsParsedOnceIntoTargetAndField) {
  const Study study = load_study(quick);
  const MapParameter gain = build_map(study, request("tvs", "controller.tvs.P2=0:0.1:2")).param;
  EXPECT_EQ(gain.key, "controller.tvs.P2");
  EXPECT_EQ(gain.target, MapTarget::controller);
  EXPECT_EQ(gain.field, "P2");
  const MapParameter nested = build_map(study, request("pd", "model.saturation.i_max=2:3:2")).param;
  EXPECT_EQ(nested.target, MapTarget::model);
  EXPECT_EQ(nested.field, "i_max");
  const MapParameter numerics = build_map(study, request("pd", "simulation.transient_periods=100:300:2")).param;
  EXPECT_EQ(numerics.target, MapTarget::simulation);
  EXPECT_EQ(numerics.field, "transient_periods");
}

// model.alpha changes the natural frequency as the stiffness gains do; a controller's damping does not.
TEST(MapStudy, NaturalFrequencyFollowsAlphaButNotTheDampingGain) {
  const Study study = load_study(quick);
  const std::vector<double> w = map_natural_frequency(build_map(study, request("pd", "model.alpha=0.1:0.2:2")));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0], std::sqrt(study.find_controller("pd")->gains.p - 1 - 0.05), 1e-15);
  EXPECT_TRUE(map_natural_frequency(build_map(study, request("pd", "controller.pd.d=0.03:0.06:2"))).empty());
}

}  // namespace
}  // namespace whirl
