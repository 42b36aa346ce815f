#include "model/rhs.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "model/rotor_system.hpp"

namespace whirl {
namespace {

TEST(Rhs, ImbalanceAndGravityEnterAsInTheEquations) {
  RotorParams rotor;
  rotor.W = 0.1;
  ControllerGains pd;
  const double Omega = 0.7, tau = 0.4;
  const State ds = derivative(rotor, pd, Omega, tau, State::Zero());
  EXPECT_NEAR(ds[2], rotor.U * Omega * Omega * std::cos(Omega * tau), 1e-15);
  EXPECT_NEAR(ds[3], rotor.U * Omega * Omega * std::sin(Omega * tau) - rotor.W, 1e-15);
}

TEST(Rhs, JacobianMatchesFiniteDifferencesInContact) {
  RotorParams rotor;
  ControllerGains tvs{ControllerKind::tvs, 0.0, 1.8, 0.05, 0.045};
  const State s(0.45, 0.3, -0.05, 0.11);  // r ≈ 0.54: in contact
  const RotorSystem system(rotor, tvs, 0.8);
  const auto mode = system.mode_at(2.0, s);
  ASSERT_TRUE(RotorSystem::in_contact(mode));
  const Eigen::Matrix4d J = system.jacobian(2.0, s, mode);
  const double h = 1e-7;
  for (int k = 0; k < 4; ++k) {
    State plus = s, minus = s;
    plus[k] += h;
    minus[k] -= h;
    const State column = (system.derivative(2.0, plus, mode) - system.derivative(2.0, minus, mode)) / (2 * h);
    EXPECT_NEAR((J.col(k) - column).norm(), 0.0, 1e-7) << "column " << k;
  }
}

TEST(RotorSystem, GuardsSignalContactAndPoleFace) {
  RotorParams rotor;
  ControllerGains pd;
  const RotorSystem system(rotor, pd, 0.5);
  RotorSystem::Guards g;
  system.guards(0.0, State(0.6, 0.0, 0, 0), g);
  EXPECT_NEAR(g[RotorSystem::contact_guard], 0.1, 1e-15);
  system.guards(0.0, State(0.0, -0.99, 0, 0), g);
  EXPECT_LT(g[RotorSystem::pole_guard(3)], 0.0);
  EXPECT_FALSE(positive_side(system.mode_at(0.0, State(0.0, -0.99, 0, 0)), RotorSystem::pole_guard(3)));
}

}  // namespace
}  // namespace whirl
