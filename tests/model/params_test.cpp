#include "model/params.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace whirl {
namespace {

// Expect validate() to reject with the named key, the value in the message.
template <class F>
void expect_rejected(F&& f, const std::string& key, const std::string& value_text) {
  try {
    f();
    FAIL() << "expected ParameterError for " << key;
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), key);
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(value_text), std::string::npos) << e.what();
  }
}

TEST(Params, PaperParametersAreValid) {
  RotorParams rotor;
  ControllerGains pd;
  ControllerGains tvs{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045};
  EXPECT_NO_THROW(validate(rotor, pd));
  EXPECT_NO_THROW(validate(rotor, tvs));
}

TEST(Params, RejectsClearanceOutsideTheGap) {
  RotorParams rotor;
  rotor.clearance = 1.0;
  expect_rejected([&] { validate(rotor); }, "model.clearance", "got 1");
  rotor.clearance = 0.0;
  expect_rejected([&] { validate(rotor); }, "model.clearance", "got 0");
}

TEST(Params, ErrorKeepsKeyValueAndRequirementApart) {
  RotorParams rotor;
  rotor.clearance = 1.5;
  try {
    validate(rotor);
    FAIL() << "expected ParameterError";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.key(), "model.clearance");
    EXPECT_EQ(e.value(), 1.5);
    EXPECT_EQ(e.requirement(), "in (0, 1)");
    EXPECT_STREQ(e.what(), "model.clearance must be in (0, 1) (got 1.5)");
  }
}

TEST(Params, RejectsNegativeAndNonFiniteValues) {
  RotorParams rotor;
  rotor.Kc = -3;
  expect_rejected([&] { validate(rotor); }, "model.Kc", "got -3");
  rotor = RotorParams{};
  rotor.U = std::numeric_limits<double>::quiet_NaN();
  expect_rejected([&] { validate(rotor); }, "model.U", "nan");
  rotor = RotorParams{};
  rotor.mu = -0.1;
  expect_rejected([&] { validate(rotor); }, "model.mu", "got -0.1");
  rotor = RotorParams{};
  ControllerGains pd;
  pd.d = -1;
  expect_rejected([&] { validate(rotor, pd); }, "controller.d", "got -1");
}

TEST(Params, RejectsStaticallyUnstableMeanGain) {
  RotorParams rotor;  // α = 0.15: the limit is 1.075
  ControllerGains pd;
  pd.p = 1.07;
  expect_rejected([&] { validate(rotor, pd); }, "controller.p", "got 1.07");
  pd.p = 1.08;
  EXPECT_NO_THROW(validate(rotor, pd));
  ControllerGains tvs{ControllerKind::tvs, 0.0, 1.0, 0.05, 0.045};
  expect_rejected([&] { validate(rotor, tvs); }, "controller.P1", "got 1");
}

TEST(Params, RejectsModulationThatMakesTheGainNegative) {
  RotorParams rotor;
  ControllerGains tvs{ControllerKind::tvs, 0.0, 1.8, -2.0, 0.045};
  expect_rejected([&] { validate(rotor, tvs); }, "controller.P2", "got -2");
}

TEST(Params, RejectsSaturationBelowTheBiasCurrent) {
  RotorParams rotor;
  rotor.saturation = {true, 0.5};
  expect_rejected([&] { validate(rotor); }, "model.saturation.i_max", "got 0.5");
  rotor.saturation = {false, 0.5};  // ignored while disabled
  EXPECT_NO_THROW(validate(rotor));
}

// What each kind means, asked of the model (every other layer asks these instead of comparing kinds): PD's
// Kp is the constant p; TVS's is P1 + P2 cos Ωτ, so its mean is P1, its modulation P2 and its peak |P1| + |P2|.
TEST(Params, EachKindSaysWhatItsGainDoesOverAPeriod) {
  const ControllerGains pd{ControllerKind::pd, 1.255, 9.0, 9.0, 0.045};  // P1, P2 unused by PD
  const ControllerGains tvs{ControllerKind::tvs, 9.0, 1.8, -0.05, 0.045};
  EXPECT_FALSE(time_varying(pd.kind));
  EXPECT_TRUE(time_varying(tvs.kind));
  EXPECT_EQ(pd.mean_gain(), 1.255);
  EXPECT_EQ(tvs.mean_gain(), 1.8);
  EXPECT_EQ(modulation_amplitude(pd), 0.0);
  EXPECT_EQ(modulation_amplitude(tvs), -0.05);  // signed: a negative P2 is a half-period shift
  EXPECT_EQ(peak_gain_magnitude(pd), 1.255);
  EXPECT_DOUBLE_EQ(peak_gain_magnitude(tvs), 1.85);
  EXPECT_STREQ(to_string(pd.kind), "pd");
  EXPECT_STREQ(kind_description(tvs.kind), "time-varying stiffness");
}

TEST(Params, StudyGainsAreTheKeysTheStudyWritesInItsOrder) {
  const std::vector<StudyGain> pd = study_gains({ControllerKind::pd, 1.255, 1.8, 0.05, 0.045});
  ASSERT_EQ(pd.size(), 2u);
  EXPECT_STREQ(pd[0].name, "p");
  EXPECT_EQ(pd[0].value, 1.255);
  EXPECT_STREQ(pd[1].name, "d");
  const std::vector<StudyGain> tvs = study_gains({ControllerKind::tvs, 1.255, 1.8, 0.05, 0.045});
  ASSERT_EQ(tvs.size(), 3u);
  EXPECT_STREQ(tvs[0].name, "P1");
  EXPECT_STREQ(tvs[1].name, "P2");
  EXPECT_EQ(tvs[1].value, 0.05);
  EXPECT_STREQ(tvs[2].name, "d");
  EXPECT_EQ(tvs[2].value, 0.045);
}

// The bound is exclusive (docs/model.md): the bias current itself is refused, anything above it is taken.
TEST(Params, SaturationTurnsAtTheBiasCurrentExclusive) {
  RotorParams rotor;
  rotor.saturation = {true, 1.0};
  expect_rejected([&] { validate(rotor); }, "model.saturation.i_max", "got 1");
  rotor.saturation = {true, 1.0005};
  EXPECT_NO_THROW(validate(rotor));
}

// The controller's check includes the rotor's: a bad rotor is refused with any gains.
TEST(Params, TheControllersCheckRefusesABadRotorToo) {
  RotorParams rotor;
  rotor.clearance = 1.5;
  expect_rejected([&] { validate(rotor, ControllerGains{}); }, "model.clearance", "got 1.5");
}

}  // namespace
}  // namespace whirl
