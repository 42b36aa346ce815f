#include "integrate/dopri5.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "integrate/rk4.hpp"

namespace whirl {
namespace {

// A harmonic oscillator y'' = −y, exact solution (cos t, −sin t).
struct Oscillator {
  using Vector = Eigen::Vector2d;
  using Mode = unsigned;
  Vector derivative(double, const Vector& y, Mode) const { return {y[1], -y[0]}; }
};

template <class Stepper>
double end_error(int steps, double span) {
  Oscillator system;
  Stepper stepper;
  Eigen::Vector2d y(1.0, 0.0);
  const double h = span / steps;
  stepper.begin(system, 0.0, y, 0u);
  for (int i = 0; i < steps; ++i) {
    stepper.attempt(system, h, 0u, 0.0, 0.0);
    stepper.accept();
  }
  return (stepper.y1() - Eigen::Vector2d(std::cos(span), -std::sin(span))).norm();
}

TEST(Dopri5, GlobalErrorFallsAtFifthOrder) {
  const double e1 = end_error<Dopri5<Oscillator>>(40, 10.0);
  const double e2 = end_error<Dopri5<Oscillator>>(80, 10.0);
  EXPECT_NEAR(std::log2(e1 / e2), 5.0, 0.3);
}

TEST(Rk4, GlobalErrorFallsAtFourthOrder) {
  const double e1 = end_error<Rk4<Oscillator>>(80, 10.0);
  const double e2 = end_error<Rk4<Oscillator>>(160, 10.0);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.2);
}

TEST(Dopri5, DenseOutputIsFourthOrderInsideTheStep) {
  Oscillator system;
  auto interior_error = [&](double h) {
    Dopri5<Oscillator> stepper;
    stepper.begin(system, 0.0, Eigen::Vector2d(1.0, 0.0), 0u);
    stepper.attempt(system, h, 0u, 0.0, 0.0);
    double worst = 0.0;
    for (double theta : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      const double t = theta * h;
      worst = std::max(worst, (stepper.dense(theta) - Eigen::Vector2d(std::cos(t), -std::sin(t))).norm());
    }
    return worst;
  };
  // Local interpolation error O(h^5): halving h divides it by ≈ 32.
  EXPECT_GT(std::log2(interior_error(0.4) / interior_error(0.2)), 4.5);
  Dopri5<Oscillator> stepper;
  stepper.begin(system, 0.0, Eigen::Vector2d(1.0, 0.0), 0u);
  stepper.attempt(system, 0.3, 0u, 0.0, 0.0);
  EXPECT_EQ(stepper.dense(1.0), stepper.y1());
  EXPECT_EQ(stepper.dense(0.0), Eigen::Vector2d(1.0, 0.0));
}

TEST(Dopri5, ErrorEstimateTracksTheTolerance) {
  Oscillator system;
  Dopri5<Oscillator> stepper;
  stepper.begin(system, 0.0, Eigen::Vector2d(1.0, 0.0), 0u);
  // atol dominates the scale here, so the scaled norm is the raw local error estimate.
  const double coarse = stepper.attempt(system, 0.1, 0u, 1e-12, 1e-9);
  const double fine = stepper.attempt(system, 0.05, 0u, 1e-12, 1e-9);
  EXPECT_GT(coarse, 1.0);
  EXPECT_NEAR(std::log2(coarse / fine), 5.0, 0.5);  // local error estimate O(h^5)
}

}  // namespace
}  // namespace whirl
