// Dormand–Prince 5(4) explicit Runge–Kutta stepper with its 4th-order continuous extension (Hairer,
// Nørsett & Wanner, "Solving ODEs I", dopri5). The stepper only takes steps and interpolates inside the
// last one; the driver decides step sizes, events and what is recorded.
#pragma once

#include <array>
#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "integrate/hybrid_system.hpp"

namespace whirl {

template <OdeSystem System>
class Dopri5 {
 public:
  using Vector = typename System::Vector;
  using Mode = typename System::Mode;
  static constexpr int order = 5;
  static constexpr bool adaptive = true;
  static constexpr int stages_per_step = 6;      // first-same-as-last: k7 of one step is k1 of the next
  static constexpr double error_exponent = 0.2;  // step control: h ∝ error^(−1/5)

  // Start a step at (t, y) on branch `mode`; the derivative there is computed unless reused.
  void begin(const System& system, double t, const Vector& y, Mode mode) {
    t0_ = t;
    start_ = time_at(system, t);
    y0_ = y;
    k1_ = system.derivative(start_, y, mode);
  }

  // Try a step of size h (h may be negative) on the branch `mode`. Fills the proposal y1() and returns the
  // scaled error norm (≤ 1 means within tolerance). Does not move the start point.
  [[gnu::flatten]] double attempt(const System& system, double h, Mode mode, double rtol, double atol) {
    static constexpr double a21 = 1.0 / 5.0;
    static constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
    static constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
    static constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                            a54 = -212.0 / 729.0;
    static constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0, a64 = 49.0 / 176.0,
                            a65 = -5103.0 / 18656.0;
    static constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0, b5 = -2187.0 / 6784.0,
                            b6 = 11.0 / 84.0;
    static constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0, e5 = -17253.0 / 339200.0,
                            e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
    static constexpr std::array<double, 5> nodes{1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0};
    h_ = h;
    dense_ready_ = false;
    // Stages in locals, stored into the members at the end: a store into a member could alias the system's
    // parameters for all the compiler knows, and it would reload them and rebuild the branch at every stage.
    const Vector y0 = y0_, k1 = k1_;
    const auto t = stage_times(system, start_, h, nodes);  // stages 6 and 7 both sit at the step's end
    system_ = &system;
    // Each stage's input as (the part known before the last stage) + (h a) × the last stage: the step is a
    // chain of dependent stages, and this leaves one multiply and one add between a stage and the next.
    const Vector k2 = system.derivative(t[0], y0 + (h * a21) * k1, mode);
    const Vector k3 = system.derivative(t[1], (y0 + h * (a31 * k1)) + (h * a32) * k2, mode);
    const Vector k4 = system.derivative(t[2], (y0 + h * (a41 * k1 + a42 * k2)) + (h * a43) * k3, mode);
    const Vector k5 = system.derivative(t[3], (y0 + h * (a51 * k1 + a52 * k2 + a53 * k3)) + (h * a54) * k4, mode);
    const Vector k6 =
        system.derivative(t[4], (y0 + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4)) + (h * a65) * k5, mode);
    const Vector y1 = (y0 + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5)) + (h * b6) * k6;
    const Vector k7 = system.derivative(t[4], y1, mode);
    k2_ = k2;
    k3_ = k3;
    k4_ = k4;
    k5_ = k5;
    k6_ = k6;
    k7_ = k7;
    y1_ = y1;
    if (rtol <= 0.0) return 0.0;  // fixed-step use
    const Vector error = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const Vector scale = atol + rtol * y0.cwiseAbs().cwiseMax(y1.cwiseAbs()).array();
    return std::sqrt((error.array() / scale.array()).square().mean());
  }

  const Vector& y0() const { return y0_; }  // the start of the last attempted step
  const Vector& y1() const { return y1_; }
  double h() const { return h_; }
  double t0() const { return t0_; }

  // y(t0 + θh), θ ∈ [0, 1], on the last attempted step. The interpolant's coefficients are formed at the
  // first call of the step: most steps are never asked for a point inside.
  Vector dense(double theta) const {
    if (!dense_ready_) build_dense();
    const double eta = 1.0 - theta;
    return y0_ + theta * (r2_ + eta * (r3_ + theta * (r4_ + eta * r5_)));
  }

  // Accept the last attempt: its end becomes the next start (FSAL: k7 is the next k1).
  void accept() {
    t0_ += h_;
    // The next start's time, taken once for all its attempts and its dense output. (Carrying the last
    // stage's rotated phase forward instead would save this sincos; it measured 3–4% per step.)
    start_ = time_at(*system_, t0_);
    y0_ = y1_;
    k1_ = k7_;
  }

 private:
  [[gnu::flatten]] void build_dense() const {
    static constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                            d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                            d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    r2_ = y1_ - y0_;
    r3_ = h_ * k1_ - r2_;
    r4_ = r2_ - h_ * k7_ - r3_;
    r5_ = h_ * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
    dense_ready_ = true;
  }

  using Time = decltype(time_at(std::declval<const System&>(), 0.0));
  const System* system_ = nullptr;
  double t0_ = 0.0, h_ = 0.0;
  Time start_{};  // the time t0 in the system's form
  Vector y0_, y1_, k1_, k2_, k3_, k4_, k5_, k6_, k7_;
  // Built lazily by a const query, so the cache is mutable; a stepper is never shared.
  mutable Vector r2_ = Vector::Zero(), r3_ = Vector::Zero(), r4_ = Vector::Zero(), r5_ = Vector::Zero();
  mutable bool dense_ready_ = false;
};

}  // namespace whirl
