// The rotor system extended by its variational equations: y = (s, vec Φ), s' = f(τ, s), Φ' = J(τ, s) Φ.
// The contact force is continuous across ε = 0, so Φ needs no jump at located events: the same guards
// switch the branch of both parts.
#pragma once

#include <Eigen/Core>

#include "model/rotor_system.hpp"

namespace whirl {

class VariationalSystem {
 public:
  static constexpr int dim = 20;
  using Vector = Eigen::Matrix<double, 20, 1>;
  using Mode = RotorSystem::Mode;
  using Guards = RotorSystem::Guards;
  static constexpr int guard_count = RotorSystem::guard_count;

  explicit VariationalSystem(const RotorSystem& rotor) : rotor_(rotor) {}

  static Vector pack(const State& s, const Eigen::Matrix4d& Phi) {
    Vector y;
    y.head<4>() = s;
    y.tail<16>() = Eigen::Map<const Eigen::Matrix<double, 16, 1>>(Phi.data());
    return y;
  }
  static State state(const Vector& y) { return y.head<4>(); }
  static Eigen::Matrix4d matrix(const Vector& y) {
    return Eigen::Map<const Eigen::Matrix4d>(y.tail<16>().data());
  }

  Vector derivative(double tau, const Vector& y, Mode mode) const {
    const State s = y.head<4>();
    const Eigen::Matrix4d Phi = matrix(y);
    return pack(rotor_.derivative(tau, s, mode), rotor_.jacobian(tau, s, mode) * Phi);
  }
  void guards(double tau, const Vector& y, Guards& g) const { rotor_.guards(tau, y.head<4>(), g); }
  Mode mode_at(double tau, const Vector& y) const { return rotor_.mode_at(tau, y.head<4>()); }
  static bool is_terminal(int guard) { return RotorSystem::is_terminal(guard); }
  static bool may_graze(const Guards& g0, const Guards& g1, const Vector& y0, const Vector& y1, double h) {
    return RotorSystem::may_graze(g0, g1, y0.head<4>(), y1.head<4>(), h);
  }

 private:
  const RotorSystem& rotor_;
};

}  // namespace whirl
