// What a run-up or a drop records as it goes (an observer of the hybrid integrator, integrate/observers.hpp):
// the largest radius and where, every contact interval, the largest contact force, a per-forcing-period
// envelope of the radius, and a decimated time history. Memory is bounded by the history's sample count.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "integrate/illinois.hpp"
#include "model/params.hpp"
#include "model/rotor_system.hpp"
#include "model/state.hpp"

namespace whirl {

// One row of the time history: τ, Ω(τ), the state and the normal contact force Kc·max(0, r − c).
struct HistorySample {
  double tau = 0.0;
  double Omega = 0.0;
  State s = State::Zero();
  double contact_force = 0.0;
};

// A contact interval [start, end] (end = the run's end when it was still in contact), with its largest normal force.
struct ContactInterval {
  double start = 0.0, end = 0.0;
  double max_force = 0.0;
  double impact_speed = 0.0;  // radial speed r' at onset (towards the ring: > 0)
};

class TransientRecorder {
 public:
  // `Omega_at(τ)` and `period_index(τ)` (the forcing period τ lies in, from 0) describe the speed;
  // `sample_time(j)` is the j-th history sample's τ (increasing), up to `max_samples` of them.
  TransientRecorder(const RotorParams& rotor, std::function<double(double)> Omega_at,
                    std::function<long(double)> period_index, std::function<double(long)> sample_time, long max_samples)
      : Kc_(rotor.Kc),
        clearance_(rotor.clearance),
        Omega_at_(std::move(Omega_at)),
        period_index_(std::move(period_index)),
        sample_time_(std::move(sample_time)),
        max_samples_(max_samples) {
    next_time_ = max_samples_ > 0 ? sample_time_(0) : std::numeric_limits<double>::infinity();
  }

  template <class Stepper>
  void on_step(const Stepper& stepper, double t0, double t1, RotorSystem::Mode mode) {
    const bool contact = RotorSystem::in_contact(mode);
    total_ += t1 - t0;
    if (contact) {
      in_contact_ += t1 - t0;
      if (!was_in_contact_) {
        const auto& y = stepper.y0();
        const double r = std::sqrt(y[0] * y[0] + y[1] * y[1]);
        contacts_.push_back({t0, t1, 0.0, r > 0.0 ? (y[0] * y[2] + y[1] * y[3]) / r : 0.0});
      }
      contacts_.back().end = t1;
    }
    was_in_contact_ = contact;
    // The radius at the step's end, and at its maximum inside the step (r r' from > 0 to < 0).
    note_radius(stepper.y1(), t1, contact);
    const double rate0 = radial_rate(stepper.y0()), rate1 = radial_rate(stepper.y1());
    if (rate0 > 0.0 && rate1 < 0.0) {
      const double theta = illinois_root(
          0.0, 1.0, rate0, rate1, 1e-9, turning_point_iterations,
          [&](double t) { return radial_rate(stepper.dense(t)); }, [](double rate) { return !(rate > 0.0); });
      note_radius(stepper.dense(theta), t0 + theta * (t1 - t0), contact);
    }
    while (next_sample_ < max_samples_ && next_time_ <= t1 + 1e-12 * std::max(1.0, std::abs(t1))) {
      const double theta = std::clamp((next_time_ - t0) / (t1 - t0), 0.0, 1.0);
      const State s = stepper.dense(theta).template head<4>();
      history_.push_back({next_time_, Omega_at_(next_time_), s, contact_force(s)});
      ++next_sample_;
      if (next_sample_ < max_samples_) next_time_ = sample_time_(next_sample_);
    }
  }

  double max_radius() const { return max_radius_; }
  double max_radius_tau() const { return max_radius_tau_; }
  double contact_time() const { return in_contact_; }
  double total_time() const { return total_; }
  const std::vector<ContactInterval>& contacts() const { return contacts_; }
  double max_contact_force() const { return max_force_; }
  double max_contact_force_tau() const { return max_force_tau_; }
  // The largest radius in each forcing period, from the first.
  const std::vector<double>& envelope() const { return envelope_; }
  const std::vector<HistorySample>& history() const { return history_; }
  std::vector<HistorySample>& history() { return history_; }

  double contact_force(const State& s) const {
    return Kc_ * std::max(0.0, std::sqrt(s[0] * s[0] + s[1] * s[1]) - clearance_);
  }

 private:
  template <class Vector>
  static double radial_rate(const Vector& y) {
    return y[0] * y[2] + y[1] * y[3];
  }

  template <class Vector>
  void note_radius(const Vector& y, double tau, bool contact) {
    const double r = std::sqrt(y[0] * y[0] + y[1] * y[1]);
    if (r > max_radius_) {
      max_radius_ = r;
      max_radius_tau_ = tau;
    }
    if (contact) {
      const double force = Kc_ * std::max(0.0, r - clearance_);
      contacts_.back().max_force = std::max(contacts_.back().max_force, force);
      if (force > max_force_) {
        max_force_ = force;
        max_force_tau_ = tau;
      }
    }
    const long k = std::max(0L, period_index_(tau));
    if (static_cast<long>(envelope_.size()) <= k) envelope_.resize(static_cast<std::size_t>(k) + 1, 0.0);
    envelope_[static_cast<std::size_t>(k)] = std::max(envelope_[static_cast<std::size_t>(k)], r);
  }

  double Kc_, clearance_;
  std::function<double(double)> Omega_at_;
  std::function<long(double)> period_index_;
  std::function<double(long)> sample_time_;
  long max_samples_;
  long next_sample_ = 0;
  double next_time_;
  double total_ = 0.0, in_contact_ = 0.0;
  bool was_in_contact_ = false;
  double max_radius_ = 0.0, max_radius_tau_ = std::numeric_limits<double>::quiet_NaN();
  double max_force_ = 0.0, max_force_tau_ = std::numeric_limits<double>::quiet_NaN();
  std::vector<ContactInterval> contacts_;
  std::vector<double> envelope_;
  std::vector<HistorySample> history_;
};

}  // namespace whirl
