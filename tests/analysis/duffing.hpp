// The double-well forced Duffing oscillator x'' + δx' − x + x³ = γ cos ωt (Guckenheimer & Holmes §2.2)
// as a guard-free hybrid system with its Jacobian, so that it runs through the same integrator, Lyapunov
// estimator, shooting and crossing locator as the rotor.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace whirl::test {

struct Duffing {
  static constexpr int dim = 2;
  using Vector = Eigen::Vector2d;
  using Mode = std::uint32_t;
  static constexpr int guard_count = 0;
  using Guards = std::array<double, 0>;
  double delta, gamma, omega;
  Vector derivative(double t, const Vector& y, Mode) const {
    return {y[1], -delta * y[1] + y[0] - y[0] * y[0] * y[0] + gamma * std::cos(omega * t)};
  }
  Eigen::Matrix2d jacobian(double, const Vector& y, Mode) const {
    Eigen::Matrix2d J;
    J << 0.0, 1.0, 1.0 - 3.0 * y[0] * y[0], -delta;
    return J;
  }
  void guards(double, const Vector&, Guards&) const {}
  Mode mode_at(double, const Vector&) const { return 0; }
  static bool is_terminal(int) { return false; }
  static bool may_graze(const Guards&, const Guards&, const Vector&, const Vector&, double) { return false; }
};

// The hardening Duffing oscillator x'' + δx' + x + βx³ = γ cos ωt: its frequency response leans to the
// right and folds over, so between its folds (ω ≈ 1.1520 … 1.2131 for δ = 0.1, β = 0.1, γ = 0.3) a small and
// a large period-1 orbit coexist, each with its own basin.
struct HardeningDuffing {
  static constexpr int dim = 2;
  using Vector = Eigen::Vector2d;
  using Mode = std::uint32_t;
  static constexpr int guard_count = 0;
  using Guards = std::array<double, 0>;
  double delta, beta, gamma, omega;
  Vector derivative(double t, const Vector& y, Mode) const {
    return {y[1], -delta * y[1] - y[0] - beta * y[0] * y[0] * y[0] + gamma * std::cos(omega * t)};
  }
  Eigen::Matrix2d jacobian(double, const Vector& y, Mode) const {
    Eigen::Matrix2d J;
    J << 0.0, 1.0, -1.0 - 3.0 * beta * y[0] * y[0], -delta;
    return J;
  }
  void guards(double, const Vector&, Guards&) const {}
  Mode mode_at(double, const Vector&) const { return 0; }
  static bool is_terminal(int) { return false; }
  static bool may_graze(const Guards&, const Guards&, const Vector&, const Vector&, double) { return false; }
};

}  // namespace whirl::test
