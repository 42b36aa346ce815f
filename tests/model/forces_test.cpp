#include "model/forces.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace whirl {
namespace {

TEST(ContactForce, NormalAlongMinusRadialFrictionAlongMinusTangential) {
  RotorParams rotor;  // Kc = 0.2, μ = 0.3, c = 0.5
  for (double psi : {0.0, 0.7, 2.0, -2.5, std::numbers::pi}) {
    const double r = 0.56, epsilon = r - rotor.clearance;
    State s(r * std::cos(psi), r * std::sin(psi), 0.0, 0.0);
    const Vec2 F = contact_force(rotor, s);
    const Vec2 radial(std::cos(psi), std::sin(psi));
    const Vec2 tangential(-std::sin(psi), std::cos(psi));  // counter-clockwise
    EXPECT_NEAR(F.dot(radial), -rotor.Kc * epsilon, 1e-15) << "ψ = " << psi;
    EXPECT_NEAR(F.dot(tangential), -rotor.mu * rotor.Kc * epsilon, 1e-15) << "ψ = " << psi;
  }
}

TEST(ContactForce, ZeroInsideTheClearance) {
  RotorParams rotor;
  EXPECT_EQ(contact_force(rotor, State(0.3, -0.39, 1.0, 1.0)), Vec2::Zero());
  EXPECT_EQ(contact_force(rotor, State(0.5, 0.0, 0.0, 0.0)), Vec2::Zero());  // ε = 0 exactly
}

TEST(ContactForce, JacobianMatchesFiniteDifferences) {
  RotorParams rotor;
  const State s(0.41, -0.33, 0.1, 0.2);
  const Eigen::Matrix2d J = contact_force_jacobian(rotor, s, true);
  const double h = 1e-7;
  for (int k = 0; k < 2; ++k) {
    State plus = s, minus = s;
    plus[k] += h;
    minus[k] -= h;
    const Vec2 column = (contact_force(rotor, plus, true) - contact_force(rotor, minus, true)) / (2 * h);
    EXPECT_NEAR((J.col(k) - column).norm(), 0.0, 1e-8);
  }
}

TEST(MagnetForce, VanishesAtTheCentreAndHasTheLinearisedStiffness) {
  RotorParams rotor;   // α = 0.15
  ControllerGains pd;  // p = 1.255, d = 0.045
  const State centre = State::Zero();
  const auto at_centre = control_currents(pd, 0.5, 0.0, centre);
  EXPECT_NEAR(magnet_force(rotor, at_centre, centre, ForceMode{}).norm(), 0.0, 1e-16);
  // Small displacement: Fx ≈ −(p − 1 − α/2) x; small velocity: Fx ≈ −d x'.
  const double x = 1e-6;
  const State displaced(x, 0, 0, 0);
  const Vec2 F = magnet_force(rotor, control_currents(pd, 0.5, 0.0, displaced), displaced, ForceMode{});
  EXPECT_NEAR(F[0] / x, -linear_stiffness(rotor, pd.p), 1e-5);
  const State moving(0, 0, x, 0);
  const Vec2 G = magnet_force(rotor, control_currents(pd, 0.5, 0.0, moving), moving, ForceMode{});
  EXPECT_NEAR(G[0] / x, -pd.d, 1e-5);
}

TEST(MagnetForce, JacobianMatchesFiniteDifferencesOnEveryBranch) {
  RotorParams rotor;
  rotor.saturation = {true, 2.0};
  ControllerGains tvs{ControllerKind::tvs, 0.0, 1.8, 0.05, 0.045};
  const State s(0.31, -0.42, 0.07, -0.12);
  const double tau = 1.3, Omega = 0.6;
  ForceMode modes[3];
  modes[1] = ForceMode(false, {CoilClip::low, CoilClip::none, CoilClip::high, CoilClip::none});
  modes[2] = ForceMode(false, {CoilClip::none, CoilClip::high, CoilClip::none, CoilClip::low});
  for (const ForceMode& mode : modes) {
    const auto currents = control_currents(tvs, Omega, tau, s);
    const auto J = magnet_force_jacobian(rotor, tvs, currents, s, mode);
    const double h = 1e-7;
    for (int k = 0; k < 4; ++k) {
      State plus = s, minus = s;
      plus[k] += h;
      minus[k] -= h;
      const Vec2 column = (magnet_force(rotor, control_currents(tvs, Omega, tau, plus), plus, mode) -
                           magnet_force(rotor, control_currents(tvs, Omega, tau, minus), minus, mode)) /
                          (2 * h);
      EXPECT_NEAR((J.col(k) - column).norm(), 0.0, 1e-7) << "column " << k;
    }
  }
}

TEST(MagnetForce, SaturationClipsCoilCurrents) {
  RotorParams rotor;
  rotor.saturation = {true, 1.5};
  ControllerGains pd;
  const State s(0.6, 0.0, 0.0, 0.0);  // a1 = 1 + 1.255·0.6 = 1.753 > 1.5, a2 = 0.247
  const auto currents = control_currents(pd, 0.5, 0.0, s);
  const ForceMode mode = force_mode_at(rotor, currents, s);
  EXPECT_EQ(mode.coil(coil_x1), CoilClip::high);
  EXPECT_EQ(mode.coil(coil_x2), CoilClip::none);
  const Vec2 F = magnet_force(rotor, currents, s, mode);
  const double F1x = 0.25 * std::pow(1.5 / 1.6, 2), F2x = 0.25 * std::pow(0.247 / 0.4, 2);
  EXPECT_NEAR(F[0], F2x - F1x + rotor.alpha * 0.6 * 0.5, 1e-12);
}

TEST(MagnetForce, ForceModeKeepsEveryBranchApart) {
  // All 2 × 3^4 branches pack into distinct values and read back as they were set.
  const CoilClip clips[3] = {CoilClip::none, CoilClip::low, CoilClip::high};
  std::vector<ForceMode> seen;
  for (int contact = 0; contact < 2; ++contact)
    for (int code = 0; code < 81; ++code) {
      std::array<CoilClip, 4> coil;
      for (int k = 0, rest = code; k < 4; ++k, rest /= 3) coil[k] = clips[rest % 3];
      ForceMode mode(contact == 1, coil);
      EXPECT_EQ(mode.contact(), contact == 1);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(mode.coil(k), coil[k]);
      mode.set_coil(2, CoilClip::high);  // one coil changed leaves the others alone
      EXPECT_EQ(mode.coil(2), CoilClip::high);
      for (int k : {0, 1, 3}) EXPECT_EQ(mode.coil(k), coil[k]);
      mode.set_coil(2, coil[2]);
      for (const ForceMode& other : seen) EXPECT_FALSE(other == mode);
      seen.push_back(mode);
    }
  EXPECT_EQ(ForceMode{}, ForceMode(false));
}

TEST(Controller, TimeVaryingStiffnessFollowsTheCosine) {
  ControllerGains tvs{ControllerKind::tvs, 0.0, 1.8, 0.05, 0.045};
  EXPECT_DOUBLE_EQ(proportional_gain(tvs, 0.5, 0.0), 1.85);
  EXPECT_NEAR(proportional_gain(tvs, 0.5, std::numbers::pi / 0.5), 1.75, 1e-15);
  ControllerGains pd;
  EXPECT_DOUBLE_EQ(proportional_gain(pd, 0.5, 3.0), 1.255);
}

}  // namespace
}  // namespace whirl
