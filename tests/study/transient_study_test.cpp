#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "study/study.hpp"
#include "study_file.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

const std::string pd = "[controller.pd]\nkind = \"pd\"\np = 1.255\nd = 0.045\n";

class TransientStudy : public test::StudyFileTest {};

TEST_F(TransientStudy, RunupAndDropTablesReadIntoTheirFields) {
  const Study s = load_study(write(pd + R"([model]
W = 0.05
[[runup]]
controller = "pd"
from = 2.0
to = 0.1
rates = [1e-4, 1e-3]
samples_per_period = 8
branch_speeds = 20
[drop]
omega = 0.4
tau = 12
duration = 300
bias = "on"
deceleration = 1e-4
)"));
  ASSERT_EQ(s.runups.size(), 1u);
  EXPECT_EQ(s.runups[0].controller, "pd");
  EXPECT_EQ(s.runups[0].from, 2.0);
  EXPECT_EQ(s.runups[0].to, 0.1);
  EXPECT_EQ(s.runups[0].rates, (std::vector<double>{1e-4, 1e-3}));
  EXPECT_EQ(s.runups[0].samples_per_period, 8);
  EXPECT_EQ(s.runups[0].branch_speeds, 20);
  ASSERT_TRUE(s.drop);
  EXPECT_EQ(s.drop->controller, "pd");  // the first controller, by default
  EXPECT_EQ(s.drop->omega, 0.4);
  EXPECT_EQ(s.drop->tau, 12.0);
  EXPECT_EQ(s.drop->duration, 300.0);
  EXPECT_TRUE(s.drop->bias_on);
  EXPECT_EQ(s.drop->deceleration, 1e-4);
}

// With [units] a table may give its rates in rpm/s: converted with the machine's ω_n (dω/dt = R ω_n²), exactly
// one of rates and rates_rpm_per_s, and never without units; drop.W is the drop's own gravity.
TEST_F(TransientStudy, RatesInRpmPerSecondNeedUnitsAndConvertWithOmegaN) {
  const std::string units = "[units]\ng0 = 0.5e-3\nm = 10.0\ni_b = 2.0\nomega_n = 316.22776601683796\n";
  const std::string head = pd + units + "[[runup]]\ncontroller = \"pd\"\nfrom = 0.1\nto = 2.0\n";
  const Study s = load_study(write(head + "rates_rpm_per_s = [955, 28648]\n[drop]\nW = 0.196\n"));
  ASSERT_TRUE(s.units);
  const double per = s.units->omega_n * s.units->omega_n * 60.0 / (2.0 * std::numbers::pi);  // rpm/s per unit rate
  ASSERT_EQ(s.runups[0].rates.size(), 2u);
  EXPECT_NEAR(s.runups[0].rates[0], 955.0 / per, 1e-15);
  EXPECT_NEAR(s.runups[0].rates[1] * per, 28648.0, 1e-9);
  EXPECT_NEAR(s.units->rpm_per_second(s.runups[0].rates[1]), 28648.0, 1e-9);
  ASSERT_TRUE(s.drop && s.drop->W);
  EXPECT_EQ(*s.drop->W, 0.196);
  EXPECT_EQ(s.rotor.W, 0.0);  // the sweeps keep the study's gravity
  EXPECT_NE(error_of(head + "rates = [1e-3]\nrates_rpm_per_s = [955]\n")
                .find("runup[0].rates_rpm_per_s must be given without rates"),
            std::string::npos);
  EXPECT_NE(error_of(pd + "[[runup]]\ncontroller = \"pd\"\nfrom = 0.1\nto = 2.0\nrates_rpm_per_s = [955]\n")
                .find("runup[0].rates_rpm_per_s must be given with a [units] table"),
            std::string::npos);
  EXPECT_NE(error_of(head + "rates_rpm_per_s = [0]\n").find("runup[0].rates_rpm_per_s[0] must be > 0"),
            std::string::npos);
}

TEST_F(TransientStudy, NoTablesNoRunsAndNoGravityNeeded) {
  const Study s = load_study(write(pd));
  EXPECT_TRUE(s.runups.empty());
  EXPECT_FALSE(s.drop);
}

TEST_F(TransientStudy, BadRampsAreRefusedAtTheirValue) {
  const std::string head = pd + "[[runup]]\ncontroller = \"pd\"\nfrom = 0.1\n";
  EXPECT_EQ(error_of(head + "to = 2.0\nrates = [0]\n"),
            "FILE:9:10: runup[0].rates[0] must be > 0 (a ramp needs a rate; the steady state at one speed is `whirl "
            "orbit`) (got 0)");
  EXPECT_EQ(error_of(head + "to = 2.0\nrates = [-1e-3]\n"),
            "FILE:9:10: runup[0].rates[0] must be > 0 (a ramp needs a rate; the steady state at one speed is `whirl "
            "orbit`) (got -0.001)");
  EXPECT_NE(error_of(head + "to = 2.0\nrates = [1e-9]\n")
                .find("runup[0].rates[0] must be large enough that the ramp "
                      "fits simulation.step_budget = 10,000,000 steps"),
            std::string::npos);
  // The budget is the study's: a larger one admits the same rate.
  EXPECT_EQ(error_of(head + "to = 2.0\nrates = [1e-6]\n[simulation]\nstep_budget = 100000000\n"), "no error");
  EXPECT_EQ(
      error_of(head + "to = 0.1\nrates = [1e-3]\n"),
      "FILE:8:6: runup[0].to must be different from the start speed 0.1 (a ramp must change the speed) (got 0.1)");
  EXPECT_EQ(error_of(head + "to = 2.0\nrates = []\n"),
            "FILE:9:9: runup[0].rates must be a non-empty array of rates |dΩ/dτ| > 0 (got [])");
  EXPECT_NE(error_of(head + "to = 2.0\n").find("runup[0].rates"), std::string::npos);
  EXPECT_NE(error_of(head + "to = 2.0\nrates = [1e-3]\ncontroller2 = 1\n").find("unknown key runup[0].controller2"),
            std::string::npos);
}

TEST_F(TransientStudy, BadDropsAreRefusedAtTheirValue) {
  EXPECT_EQ(error_of(pd + "[drop]\nomega = 0.3\n"),
            "FILE:5:1: model.W must be > 0 for a drop (the rotor falls onto the auxiliary bearing under gravity W) "
            "(got 0, the default; or set drop.W, the gravity of the drop alone)");
  EXPECT_EQ(error_of(pd + "[model]\nW = 0\n[drop]\nomega = 0.3\n"),
            "FILE:6:5: model.W must be > 0 for a drop (the rotor falls onto the auxiliary bearing under gravity W) "
            "(got 0; or set drop.W, the gravity of the drop alone)");
  // drop.W: the drop's own gravity (a vertical-shaft study dropping the machine laid horizontal), > 0 itself.
  EXPECT_EQ(error_of(pd + "[model]\nW = 0\n[drop]\nomega = 0.3\nW = 0.1\n"), "no error");
  EXPECT_EQ(error_of(pd + "[drop]\nW = 0\n"),
            "FILE:6:5: drop.W must be > 0 for a drop (the rotor falls onto the auxiliary bearing under gravity W) "
            "(got 0)");
  const std::string grav = pd + "[model]\nW = 0.05\n[drop]\n";
  EXPECT_EQ(error_of(grav + "tau = -1\n"), "FILE:8:7: drop.tau must be ≥ 0 (got -1)");
  EXPECT_EQ(error_of(grav + "bias = \"half\"\n").rfind("FILE:8:8: drop.bias must be one of", 0), 0u);
  EXPECT_EQ(error_of(grav + "omega = 0.5\nduration = 100\ndeceleration = 0.01\n"),
            "FILE:10:16: drop.deceleration must be < drop.omega / drop.duration = 0.005 (the spin must stay > 0 while "
            "the rotor coasts) (got 0.01)");
  EXPECT_NE(error_of(grav + "controller = \"tvs\"\n").find("drop.controller must be a controller of the study (pd)"),
            std::string::npos);
  // An override names itself.
  EXPECT_EQ(error_of(grav, {"drop.tau=-2"}), "--set drop.tau=-2: drop.tau must be ≥ 0 (got -2)");
}

}  // namespace
}  // namespace whirl
