// Any hybrid System extended by its variational equations: y = (s, vec Φ), s' = f(t, s), Φ' = J(t, s) Φ.
// The same guards switch the branch of both parts; Φ needs no jump at a located event because the rotor's
// forces are continuous there (only their derivatives jump). Shooting, Floquet multipliers and the flow's
// Jacobian all integrate this one system.
#pragma once

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "integrate/hybrid_system.hpp"

namespace whirl {

template <DifferentiableHybridSystem System>
class Variational {
 public:
  static constexpr int n = System::dim;
  static constexpr int dim = n + n * n;
  using Vector = Eigen::Matrix<double, dim, 1>;
  using Mode = typename System::Mode;
  using Guards = typename System::Guards;
  using Base = typename System::Vector;
  using Matrix = Eigen::Matrix<double, n, n>;
  static constexpr int guard_count = System::guard_count;

  explicit Variational(const System& system) : system_(system) {}

  static Vector pack(const Base& s, const Matrix& Phi) {
    Vector y;
    y.template head<n>() = s;
    y.template tail<n * n>() = Eigen::Map<const Eigen::Matrix<double, n * n, 1>>(Phi.data());
    return y;
  }
  static Base state(const Vector& y) { return y.template head<n>(); }
  static Matrix matrix(const Vector& y) { return Eigen::Map<const Matrix>(y.template tail<n * n>().data()); }

  // Stage times are the underlying system's (its forcing phase serves both parts).
  auto time_at(double t) const { return whirl::time_at(system_, t); }
  template <class Time, std::size_t N>
  auto stage_times(const Time& start, double h, const std::array<double, N>& nodes) const {
    return whirl::stage_times(system_, start, h, nodes);
  }
  template <class Time>
  Vector derivative(const Time& t, const Vector& y, Mode mode) const {
    const Base s = y.template head<n>();
    return pack(system_.derivative(t, s, mode), system_.jacobian(t, s, mode) * matrix(y));
  }
  void guards(double t, const Vector& y, Guards& g) const { system_.guards(t, y.template head<n>(), g); }
  Mode mode_at(double t, const Vector& y) const { return system_.mode_at(t, y.template head<n>()); }
  static bool is_terminal(int guard) { return System::is_terminal(guard); }
  static bool may_graze(const Guards& g0, const Guards& g1, const Vector& y0, const Vector& y1, double h) {
    return System::may_graze(g0, g1, y0.template head<n>(), y1.template head<n>(), h);
  }

 private:
  const System& system_;
};

}  // namespace whirl
