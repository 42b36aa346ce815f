// Classical fixed-step Runge–Kutta 4 with a cubic Hermite continuous extension. It is the baseline the
// benchmarks compare against (and what the independent reference implementation behind tests/golden used).
#pragma once

#include <array>

#include <Eigen/Core>

#include "integrate/hybrid_system.hpp"

namespace whirl {

template <OdeSystem System>
class Rk4 {
 public:
  using Vector = typename System::Vector;
  using Mode = typename System::Mode;
  static constexpr int order = 4;
  static constexpr bool adaptive = false;
  static constexpr int stages_per_step = 4;
  static constexpr double error_exponent = 0.2;  // unused: fixed steps

  void begin(const System& system, double t, const Vector& y, Mode mode) {
    t0_ = t;
    y0_ = y;
    k1_ = system.derivative(t, y, mode);
  }

  double attempt(const System& system, double h, Mode mode, double, double) {
    static constexpr std::array<double, 2> nodes{0.5, 1.0};
    h_ = h;
    const auto t = stage_times(system, time_at(system, t0_), h, nodes);
    const Vector k2 = system.derivative(t[0], y0_ + (h / 2.0) * k1_, mode);
    const Vector k3 = system.derivative(t[0], y0_ + (h / 2.0) * k2, mode);
    const Vector k4 = system.derivative(t[1], y0_ + h * k3, mode);
    y1_ = y0_ + (h / 6.0) * (k1_ + 2.0 * k2 + 2.0 * k3 + k4);
    // The end-point derivative is needed by the Hermite interpolant and is the next step's k1.
    f1_ = system.derivative(t[1], y1_, mode);
    return 0.0;
  }

  const Vector& y0() const { return y0_; }  // the start of the last attempted step
  const Vector& y1() const { return y1_; }
  double h() const { return h_; }
  double t0() const { return t0_; }

  Vector dense(double theta) const {
    const double t2 = theta * theta, t3 = t2 * theta;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + theta, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    return h00 * y0_ + (h10 * h_) * k1_ + h01 * y1_ + (h11 * h_) * f1_;
  }

  void accept() {
    t0_ += h_;
    y0_ = y1_;
    k1_ = f1_;
  }

 private:
  double t0_ = 0.0, h_ = 0.0;
  // Zeroed so that an integrator that never began (a non-finite start) holds no indeterminate values.
  Vector y0_ = Vector::Zero(), y1_ = Vector::Zero(), k1_ = Vector::Zero(), f1_ = Vector::Zero();
};

}  // namespace whirl
