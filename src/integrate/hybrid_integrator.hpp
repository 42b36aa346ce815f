// Drives a stepper through a hybrid (piecewise-smooth) system: adapts or fixes the step, hits requested
// times exactly, and locates every guard crossing (contact onset/release, coil clip points, pole face) on
// the step's dense output, then ends the step exactly there and switches branch. Within a step the right-
// hand side is one smooth branch, so the stepper keeps its order through the non-smooth force.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "base/check.hpp"
#include "integrate/hybrid_system.hpp"
#include "integrate/illinois.hpp"
#include "integrate/solver.hpp"

namespace whirl {

// An observer that records nothing.
struct NoObserver {
  template <class Stepper, class Mode>
  void on_step(const Stepper&, double, double, Mode) {}
};

// The same system with its branch read off the state at every evaluation, as an integrator that ignores the
// non-smoothness sees it. Only for measuring what locating events buys (SolverSettings::locate_events).
template <HybridSystem System>
struct PhysicalBranches : System {
  explicit PhysicalBranches(const System& system) : System(system) {}
  template <class Time>
  typename System::Vector derivative(const Time& t, const typename System::Vector& y, typename System::Mode) const {
    return System::derivative(t, y, System::mode_at(tau_of(t), y));
  }
};

template <HybridSystem System, class Stepper>
class HybridIntegrator {
 public:
  using Vector = typename System::Vector;
  using Mode = typename System::Mode;
  using Guards = typename System::Guards;

  // `period` sets the step scale: fixed steps are period/steps_per_period, aligned to t0.
  HybridIntegrator(const System& system, double t0, const Vector& y0, const SolverSettings& settings, double period)
      : system_(system), settings_(settings), t_(t0), grid_origin_(t0), y_(y0) {
    fixed_step_ = period / settings.steps_per_period;
    max_step_ = Stepper::adaptive ? settings.max_step_periods * period : fixed_step_;
    h_ = fixed_step_;
    if (!y0.allFinite()) {
      outcome_ = Outcome::diverged;
      end_tau_ = t0;
      return;
    }
    mode_ = system_.mode_at(t0, y0);
    for (int j = 0; j < System::guard_count; ++j)
      if (System::is_terminal(j) && !positive_side(mode_, j)) {
        outcome_ = Outcome::struck_stator;
        end_tau_ = t0;
        return;
      }
    stepper_.begin(system_, t_, y_, mode_);
    ++stats_.rhs_evaluations;
    system_.guards(t_, y_, guards_start_);
  }

  double t() const { return t_; }
  const Vector& y() const { return y_; }
  Mode mode() const { return mode_; }
  Outcome outcome() const { return outcome_; }
  double end_tau() const { return end_tau_; }  // τ of the strike, divergence or unresolved stop
  // What the run has cost so far, dense-output stages of the stepper included.
  IntegrationStats stats() const {
    IntegrationStats stats = stats_;
    if constexpr (requires { stepper_.dense_evaluations(); }) stats.rhs_evaluations += stepper_.dense_evaluations();
    return stats;
  }

  // Integrate to exactly t_end. Returns Outcome::running when t_end was reached.
  template <class Observer>
  Outcome advance_to(double t_end, Observer& observer) {
    while (outcome_ == Outcome::running && t_ < t_end) {
      if (stats_.attempts() >= settings_.step_budget) {
        finish(Outcome::step_budget_exhausted, t_);
        break;
      }
      bool lands_on_end = false;
      double h = step_toward(t_end, lands_on_end);
      const double error = attempt(h);
      if (!stepper_.y1().allFinite() || !(error <= 1.0)) {
        if (Stepper::adaptive && h > min_step()) {
          if (!std::isfinite(error) || !stepper_.y1().allFinite())
            h_ = h * nonfinite_step_shrink;
          else
            h_ = h * std::max(step_shrink_limit, step_safety * step_factor(error));
          ++stats_.rejected;
          continue;
        }
        if (!stepper_.y1().allFinite()) {
          finish(Outcome::diverged, t_);
          break;
        }
        if (Stepper::adaptive) {  // the error is still too large at the smallest step τ can resolve
          finish(Outcome::step_size_underflow, t_);
          break;
        }
      }
      int guard = -1;
      double theta = first_crossing(guard);
      if (guard >= 0) {
        WHIRL_DEBUG_ASSERT(theta >= 0.0 && theta <= 1.0, "an event located outside its step");
        land_on_root(guard, theta, h);
        WHIRL_DEBUG_ASSERT(stepper_.h() <= h, "the step ended at an event lies beyond the step it was found in");
        lands_on_end = false;
      }
      const double t_start = t_;
      const double t_stop = lands_on_end ? t_end : t_ + stepper_.h();
      WHIRL_DEBUG_ASSERT(t_stop > t_start, "time does not advance");
      WHIRL_DEBUG_ASSERT(stepper_.y1().allFinite(), "an accepted step with a non-finite state");
      observer.on_step(stepper_, t_start, t_stop, mode_);
      ++stats_.steps;
      stepper_.accept();
      y_ = stepper_.y1();
      t_ = t_stop;
      if (guard >= 0)
        system_.guards(t_, y_, guards_start_);  // the step was redone: its end moved
      else
        guards_start_ = guards_end_;
      if (Stepper::adaptive && guard < 0 && !lands_on_end)
        h_ = std::min(max_step_, h * std::min(step_growth_limit,
                                              error > 0.0 ? step_safety * step_factor(error) : step_growth_limit));
      if (guard >= 0) {
        ++stats_.events;
        mode_ = crossed_mode(mode_, guard);
        if (System::is_terminal(guard)) {
          finish(Outcome::struck_stator, t_);
          break;
        }
        stepper_.begin(system_, t_, y_, mode_);  // the new branch has a different derivative
        ++stats_.rhs_evaluations;
      } else if (lands_on_end) {
        stepper_.begin(system_, t_, y_, mode_);  // restart exactly at t_end, where t_ was set exactly
        ++stats_.rhs_evaluations;
      }
    }
    return outcome_;
  }

  Outcome advance_to(double t_end) {
    NoObserver none;
    return advance_to(t_end, none);
  }

 private:
  static constexpr double guard_zero = 1e-14;  // |g| below this counts as on the surface, not across it

  // error^(−1/q): the stepper's own form when it has one (see Dop853::step_factor), else pow.
  static double step_factor(double error) {
    if constexpr (requires { Stepper::step_factor(error); })
      return Stepper::step_factor(error);
    else
      return std::pow(error, -Stepper::error_exponent);
  }

  double min_step() const { return 1e-13 * std::max(1.0, std::abs(t_)); }

  double attempt(double h) {
    stats_.rhs_evaluations += Stepper::stages_per_step;
    return stepper_.attempt(system_, h, mode_, Stepper::adaptive ? settings_.rtol : 0.0, settings_.atol);
  }

  // The next step's size: adaptive h_, or up to the next fixed-grid point; never past t_end.
  double step_toward(double t_end, bool& lands_on_end) {
    double target;
    if (Stepper::adaptive) {
      target = t_ + h_;
    } else {
      const double index = std::floor((t_ - grid_origin_) / fixed_step_ + 1e-7) + 1.0;
      target = grid_origin_ + index * fixed_step_;
    }
    // Snap to t_end rather than leave a sliver step after it.
    if (target >= t_end - 1e-9 * std::max(fixed_step_, 1e-300) || target >= t_end) {
      lands_on_end = true;
      return t_end - t_;
    }
    lands_on_end = false;
    return target - t_;
  }

  bool crossed(int j, double g) const { return positive_side(mode_, j) ? g < -guard_zero : g > guard_zero; }

  // Earliest guard crossing inside the last attempted step, found on the dense output. Returns θ and the
  // guard index (or guard = −1 when the step crosses nothing). The end of the step is checked first; the
  // inside only when the system says the step came within reach of a surface (a graze).
  double first_crossing(int& guard) {
    guard = -1;
    system_.guards(t_ + stepper_.h(), stepper_.y1(), guards_end_);
    if (!crossing_in(0.0, 1.0, guards_end_, guard, root_) &&
        System::may_graze(guards_start_, guards_end_, y_, stepper_.y1(), stepper_.h())) {
      Guards g;
      double theta_prev = 0.0;
      for (double theta : {0.25, 0.5, 0.75}) {
        system_.guards(t_ + theta * stepper_.h(), stepper_.dense(theta), g);
        if (crossing_in(theta_prev, theta, g, guard, root_)) break;
        theta_prev = theta;
      }
    }
    return guard >= 0 ? root_ : 1.0;
  }

  // The earliest root in (a, b] among the guards whose value g at θ = b is across their surface.
  bool crossing_in(double a, double b, const Guards& g, int& guard, double& root) const {
    root = 2.0;
    bool any = false;  // most steps cross nothing: one pass without branches finds that out
    for (int j = 0; j < System::guard_count; ++j) any |= crossed(j, g[j]);
    if (!any) return false;
    for (int j = 0; j < System::guard_count; ++j) {
      if (!settings_.locate_events && !System::is_terminal(j)) continue;
      if (!crossed(j, g[j])) continue;
      const double r = find_root(j, a, b);
      if (r < root) {
        root = r;
        guard = j;
      }
    }
    return guard >= 0;
  }

  double guard_at(int j, double theta) const {
    Guards g;
    system_.guards(t_ + theta * stepper_.h(), stepper_.dense(theta), g);
    return g[j];
  }

  // Root of guard j on the dense output between θa (not crossed) and θb (crossed), to about 1e-15 in τ.
  // The root sought is where crossed() switches, a hair across the surface, so the values are measured
  // from there. With the surface itself as zero, the secant steps converge just short of the switch and
  // only the Illinois halvings close the bracket (core_bench at Ω = 0.45, with the contact statistics' roots:
  // the roots that need more than 11 evaluations went from 55% to 17%, the mean from 20 to 9).
  double find_root(int j, double a, double b) const {
    const double tol = 1e-15 / std::max(std::abs(stepper_.h()), 1e-300);
    const bool positive = positive_side(mode_, j);
    const double switch_at = positive ? -guard_zero : guard_zero;
    const auto value = [&](double theta) { return guard_at(j, theta) - switch_at; };
    return illinois_root(a, b, value(a), value(b), tol, event_root_iterations, value,
                         [&](double v) { return positive ? v < 0.0 : v > 0.0; });
  }

  // Redo the step so that it ends on the root of guard j: step to the interpolant's root, then correct with
  // Newton on the true end state (slope from the dense output). The target is a hair across the surface
  // (2·guard_zero) so that the new branch starts on its own side and the switch is never seen twice.
  void land_on_root(int j, double theta, double h) {
    const double lo = std::max(0.0, theta - 1e-6), hi = std::min(1.0, theta + 1e-6);
    const double slope = (guard_at(j, hi) - guard_at(j, lo)) / ((hi - lo) * h);
    const double target = positive_side(mode_, j) ? -2.0 * guard_zero : 2.0 * guard_zero;
    double h_event = theta * h;
    attempt(h_event);
    for (int polish = 0; polish < 4 && slope != 0.0 && std::isfinite(slope); ++polish) {
      Guards g;
      system_.guards(t_ + h_event, stepper_.y1(), g);
      const double correction = (target - g[j]) / slope;
      if (std::abs(correction) <= 1e-14 * std::max(1.0, std::abs(h)) && crossed(j, g[j])) break;
      h_event += correction;
      attempt(h_event);
      ++stats_.event_polish_steps;
    }
  }

  void finish(Outcome outcome, double tau) {
    outcome_ = outcome;
    end_tau_ = tau;
  }

  const System& system_;
  SolverSettings settings_;
  Stepper stepper_;
  double t_, grid_origin_;
  Vector y_;
  Mode mode_ = 0;
  double h_ = 0.0, fixed_step_ = 0.0, max_step_ = 0.0;
  Outcome outcome_ = Outcome::running;
  double end_tau_ = std::numeric_limits<double>::quiet_NaN();
  IntegrationStats stats_;
  Guards guards_start_{}, guards_end_{};  // at the current point and at the end of the attempted step
  double root_ = 1.0;
};

}  // namespace whirl
