#include "model/ramp_system.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "model/rotor_system.hpp"

namespace whirl {
namespace {

RotorParams contact_rotor() {
  RotorParams r;
  r.W = 0.05;
  return r;
}

ControllerGains tvs() {
  ControllerGains g;
  g.kind = ControllerKind::tvs;
  g.P1 = 1.8;
  g.P2 = 0.05;
  g.d = 0.045;
  return g;
}

// At rate 0 the ramp is the constant-speed rotor: the same right-hand side, contact and TVS gain included.
TEST(RampSystem, AtRateZeroItIsTheConstantSpeedRotor) {
  const double Omega = 0.7;
  const RotorSystem fixed(contact_rotor(), tvs(), Omega);
  const RampSystem ramp(contact_rotor(), tvs(), SpeedRamp{0.0, 0.0, Omega, 0.0});
  const State s(0.45, -0.31, 0.2, -0.1);  // in contact: r = 0.546 > 0.5
  for (double tau : {0.0, 1.3, 57.9, 1234.5}) {
    const auto mode = fixed.mode_at(tau, s);
    EXPECT_EQ(mode, ramp.mode_at(tau, s));
    EXPECT_TRUE(RotorSystem::in_contact(mode));
    const State a = fixed.derivative(tau, s, mode), b = ramp.derivative(tau, s, mode);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12) << tau;
  }
}

// The imbalance at the instantaneous phase carries the tangential term U·Ω̇ (sin φ, −cos φ).
TEST(RampSystem, ImbalanceHasTheTangentialTermOfTheAcceleration) {
  RotorParams rotor;
  rotor.U = 0.3;
  const double rate = 2e-3, Omega0 = 0.4, phase0 = 0.25;
  const SpeedRamp ramp{0.0, phase0, Omega0, rate};
  const RampSystem system(rotor, tvs(), ramp);
  const State s(0.01, 0.02, 0.0, 0.0);
  for (double tau : {0.0, 10.0, 300.0}) {
    const double Omega = Omega0 + rate * tau, phi = phase0 + Omega0 * tau + 0.5 * rate * tau * tau;
    EXPECT_DOUBLE_EQ(ramp.Omega_at(tau), Omega);
    EXPECT_NEAR(ramp.phase_at(tau), phi, 1e-12 * std::max(1.0, phi));
    // The same state at the same Ω and phase with the imbalance switched off isolates the imbalance.
    RotorParams none = rotor;
    none.U = 0.0;
    const RampSystem bare(none, tvs(), ramp);
    const auto mode = system.mode_at(tau, s);
    const State f = system.derivative(tau, s, mode) - bare.derivative(tau, s, mode);
    EXPECT_NEAR(f[2], rotor.U * (Omega * Omega * std::cos(phi) + rate * std::sin(phi)), 1e-12);
    EXPECT_NEAR(f[3], rotor.U * (Omega * Omega * std::sin(phi) - rate * std::cos(phi)), 1e-12);
  }
}

// A step's stage phases rotated from its start agree with the library at each stage.
TEST(RampSystem, StagePhasesAgreeWithTheLibrary) {
  const SpeedRamp ramp{5.0, 1.0, 1.7, -3e-4};
  const RampSystem system(RotorParams{}, tvs(), ramp);
  const std::array<double, 5> nodes{0.0, 0.1, 0.37, 0.8, 1.0};
  for (double h : {1e-3, 0.2, 0.9}) {
    const RampTime start = system.time_at(812.3);
    const auto stages = system.stage_times(start, h, nodes);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const RampTime exact = system.time_at(812.3 + nodes[i] * h);
      EXPECT_NEAR(stages[i].cos, exact.cos, 1e-12);
      EXPECT_NEAR(stages[i].sin, exact.sin, 1e-12);
      EXPECT_NEAR(stages[i].Omega, exact.Omega, 1e-15);
    }
  }
}

// The phase advance is inverted exactly, also as the rate goes to zero.
TEST(SpeedRamp, TimeAtAdvanceInvertsThePhase) {
  for (double rate : {1e-3, 1e-9, 0.0, -2e-4}) {
    const SpeedRamp ramp{3.0, 0.5, 0.8, rate};
    for (double advance : {0.0, 1.0, 100.0}) {
      const double tau = ramp.tau_at_advance(advance);
      EXPECT_NEAR(ramp.phase_at(tau) - ramp.phase0, advance, 1e-10 * std::max(1.0, advance)) << rate;
    }
  }
}

// With the supply cut the magnets hold their bias (bias_only) or pull nothing (off).
TEST(RampSystem, CutSupplyLeavesTheBiasOrNothing) {
  RotorParams rotor;
  rotor.U = 0.0;
  rotor.alpha = 0.0;
  const SpeedRamp ramp{0.0, 0.0, 0.5, 0.0};
  const State s(0.2, -0.1, 0.3, 0.0);
  const RampSystem off(rotor, tvs(), ramp, MagnetSupply::off), bias(rotor, tvs(), ramp, MagnetSupply::bias_only);
  const State f_off = off.derivative(0.0, s, off.mode_at(0.0, s));
  EXPECT_DOUBLE_EQ(f_off[2], 0.0);
  EXPECT_DOUBLE_EQ(f_off[3], -rotor.W);
  const State f_bias = bias.derivative(0.0, s, bias.mode_at(0.0, s));
  // ¼ (1/(1 − x)² − 1/(1 + x)²) at x = 0.2: the bias pair's negative stiffness, whatever the velocity.
  EXPECT_NEAR(f_bias[2], 0.25 * (1.0 / (0.8 * 0.8) - 1.0 / (1.2 * 1.2)), 1e-15);
  EXPECT_NEAR(f_bias[3], 0.25 * (1.0 / (1.1 * 1.1) - 1.0 / (0.9 * 0.9)), 1e-15);
}

}  // namespace
}  // namespace whirl
