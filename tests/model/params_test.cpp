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

}  // namespace
}  // namespace whirl
