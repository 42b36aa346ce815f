// Observers of a hybrid integration: each sees every accepted step (its interval, branch and dense output)
// and records one thing. The stepper and the driver know nothing about what is recorded.
#pragma once

#include <cmath>
#include <vector>

#include "integrate/illinois.hpp"
#include "model/rotor_system.hpp"
#include "model/state.hpp"

namespace whirl {

// Samples the state at τ = τ0 + j·Δτ (j = 0 … count−1) from the dense output: the time series that
// spectra and orbit plots use. Samples land exactly on their times, not on step ends.
class TimeSeriesRecorder {
 public:
  TimeSeriesRecorder(double tau0, double dtau, int count) : tau0_(tau0), dtau_(dtau), count_(count) {
    tau_.reserve(count);
    states_.reserve(count);
  }
  template <class Stepper>
  void on_step(const Stepper& stepper, double t0, double t1, RotorSystem::Mode) {
    while (next_ < count_) {
      const double tau = tau0_ + next_ * dtau_;
      if (tau > t1 + 1e-12 * std::max(1.0, std::abs(t1))) break;
      const double theta = std::clamp((tau - t0) / (t1 - t0), 0.0, 1.0);
      tau_.push_back(tau);
      states_.push_back(stepper.dense(theta).template head<4>());
      ++next_;
    }
  }
  const std::vector<double>& tau() const { return tau_; }
  const std::vector<State>& states() const { return states_; }

 private:
  double tau0_, dtau_;
  int count_, next_ = 0;
  std::vector<double> tau_;
  std::vector<State> states_;
};

// Time in contact (exact: the contact branch is constant between located events) and the largest radius.
// The radius is taken at every step's end, and inside a step only where it has a maximum there: the
// radial rate r r' goes from positive at the start to negative at the end. A step is one smooth branch
// resolved to the tolerance, so its radius has at most one extremum; there the maximum is located as the
// root of r r' on the dense output (illinois.hpp), and no other step needs its dense output (DOP853 would pay three
// more stages per step for points below the step's ends).
class ContactStatistics {
 public:
  template <class Stepper>
  void on_step(const Stepper& stepper, double t0, double t1, RotorSystem::Mode mode) {
    total_ += t1 - t0;
    if (RotorSystem::in_contact(mode)) in_contact_ += t1 - t0;
    const auto& end = stepper.y1();
    max_radius_ = std::max(max_radius_, std::sqrt(end[0] * end[0] + end[1] * end[1]));
    const double rate0 = radial_rate(stepper.y0()), rate1 = radial_rate(end);
    if (rate0 > 0.0 && rate1 < 0.0) max_radius_ = std::max(max_radius_, turning_radius(stepper, rate0, rate1));
  }
  double contact_fraction() const { return total_ > 0.0 ? in_contact_ / total_ : 0.0; }
  double max_radius() const { return max_radius_; }

 private:
  template <class Vector>
  static double radial_rate(const Vector& y) {  // r r' = x x' + y y'
    return y[0] * y[2] + y[1] * y[3];
  }

  // The radius where r r' = 0 inside the step (r r' = a > 0 at θ = 0, b < 0 at θ = 1), to 1e-9 in θ. The
  // radius is stationary there, so its error is of the order of the square of that.
  template <class Stepper>
  static double turning_radius(const Stepper& stepper, double a, double b) {
    const double theta = illinois_root(
        0.0, 1.0, a, b, 1e-9, turning_point_iterations, [&](double t) { return radial_rate(stepper.dense(t)); },
        [](double rate) { return !(rate > 0.0); });
    const auto y = stepper.dense(theta);
    return std::sqrt(y[0] * y[0] + y[1] * y[1]);
  }

  double total_ = 0.0, in_contact_ = 0.0, max_radius_ = 0.0;
};

// Fan one step out to several observers.
template <class... Observers>
struct ObserverSet {
  std::tuple<Observers&...> observers;
  explicit ObserverSet(Observers&... o) : observers(o...) {}
  template <class Stepper, class Mode>
  void on_step(const Stepper& stepper, double t0, double t1, Mode mode) {
    std::apply([&](auto&... o) { (o.on_step(stepper, t0, t1, mode), ...); }, observers);
  }
};

}  // namespace whirl
