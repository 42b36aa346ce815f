#include "integrate/dop853.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "integrate/dopri5.hpp"
#include "integrate/hybrid_integrator.hpp"
#include "integrate/stroboscope.hpp"

namespace whirl {
namespace {

// A harmonic oscillator y'' = −y, exact solution (cos t, −sin t).
struct Oscillator {
  using Vector = Eigen::Vector2d;
  using Mode = unsigned;
  Vector derivative(double, const Vector& y, Mode) const { return {y[1], -y[0]}; }
};

double end_error(int steps, double span) {
  Oscillator system;
  Dop853<Oscillator> stepper;
  const double h = span / steps;
  stepper.begin(system, 0.0, Eigen::Vector2d(1.0, 0.0), 0u);
  for (int i = 0; i < steps; ++i) {
    stepper.attempt(system, h, 0u, 0.0, 0.0);
    stepper.accept();
  }
  return (stepper.y1() - Eigen::Vector2d(std::cos(span), -std::sin(span))).norm();
}

TEST(Dop853Tableau, StagesAreConsistentAndWeightsIntegratePolynomialsToDegreeSeven) {
  using T = Dop853Tableau;
  // Each stage's row sum is its node (the stage sees t + c h); a typo in one digit breaks it.
  const std::array<std::pair<double, double>, 14> rows{{
      {T::a21, T::c2},
      {T::a31 + T::a32, T::c3},
      {T::a41 + T::a43, T::c4},
      {T::a51 + T::a53 + T::a54, T::c5},
      {T::a61 + T::a64 + T::a65, T::c6},
      {T::a71 + T::a74 + T::a75 + T::a76, T::c7},
      {T::a81 + T::a84 + T::a85 + T::a86 + T::a87, T::c8},
      {T::a91 + T::a94 + T::a95 + T::a96 + T::a97 + T::a98, T::c9},
      {T::a101 + T::a104 + T::a105 + T::a106 + T::a107 + T::a108 + T::a109, T::c10},
      {T::a111 + T::a114 + T::a115 + T::a116 + T::a117 + T::a118 + T::a119 + T::a1110, T::c11},
      {T::a121 + T::a124 + T::a125 + T::a126 + T::a127 + T::a128 + T::a129 + T::a1210 + T::a1211, 1.0},
      {T::a141 + T::a147 + T::a148 + T::a149 + T::a1410 + T::a1411 + T::a1412 + T::a1413, T::c14},
      {T::a151 + T::a156 + T::a157 + T::a158 + T::a1511 + T::a1512 + T::a1513 + T::a1514, T::c15},
      {T::a161 + T::a166 + T::a167 + T::a168 + T::a169 + T::a1613 + T::a1614 + T::a1615, T::c16},
  }};
  for (const auto& [sum, node] : rows) EXPECT_NEAR(sum, node, 1e-14);
  // Σ b_i c_i^(q−1) = 1/q for q = 1…8: the quadrature conditions of an 8th-order method.
  const std::array<std::pair<double, double>, 8> weights{{{T::b1, 0.0},
                                                          {T::b6, T::c6},
                                                          {T::b7, T::c7},
                                                          {T::b8, T::c8},
                                                          {T::b9, T::c9},
                                                          {T::b10, T::c10},
                                                          {T::b11, T::c11},
                                                          {T::b12, 1.0}}};
  for (int q = 1; q <= 8; ++q) {
    double sum = 0.0;
    for (const auto& [b, c] : weights) sum += b * std::pow(c, q - 1);
    EXPECT_NEAR(sum, 1.0 / q, 1e-14) << "q = " << q;
  }
  // Both embedded solutions are consistent: the error weights sum to zero.
  EXPECT_NEAR(T::e5_1 + T::e5_6 + T::e5_7 + T::e5_8 + T::e5_9 + T::e5_10 + T::e5_11 + T::e5_12, 0.0, 1e-14);
  EXPECT_NEAR(T::b3_1 + T::b3_9 + T::b3_12, 1.0, 1e-14);
}

TEST(Dop853, GlobalErrorFallsAtEighthOrder) {
  const double e1 = end_error(10, 10.0);
  const double e2 = end_error(20, 10.0);
  EXPECT_GT(e2, 1e-13);  // still above rounding, so the ratio measures the method
  EXPECT_NEAR(std::log2(e1 / e2), 8.0, 0.4);
}

TEST(Dop853, DenseOutputIsSeventhOrderInsideTheStepAndExactAtItsEnds) {
  Oscillator system;
  auto interior_error = [&](double h) {
    Dop853<Oscillator> stepper;
    stepper.begin(system, 0.0, Eigen::Vector2d(1.0, 0.0), 0u);
    stepper.attempt(system, h, 0u, 0.0, 0.0);
    double worst = 0.0;
    for (double theta : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      const double t = theta * h;
      worst = std::max(worst, (stepper.dense(theta) - Eigen::Vector2d(std::cos(t), -std::sin(t))).norm());
    }
    return worst;
  };
  // Local interpolation error O(h^8): halving h divides it by ≈ 256.
  EXPECT_GT(std::log2(interior_error(1.6) / interior_error(0.8)), 7.5);
  Dop853<Oscillator> stepper;
  stepper.begin(system, 0.0, Eigen::Vector2d(1.0, 0.0), 0u);
  stepper.attempt(system, 0.3, 0u, 0.0, 0.0);
  EXPECT_EQ(stepper.dense_evaluations(), 0);  // nothing asked for the inside yet
  EXPECT_EQ(stepper.dense(1.0), stepper.y1());
  EXPECT_EQ(stepper.dense(0.0), Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(stepper.dense_evaluations(), Dop853<Oscillator>::dense_stages);  // built once per step
}

TEST(Dop853, ErrorEstimateFallsAtEighthOrder) {
  Oscillator system;
  Dop853<Oscillator> stepper;
  stepper.begin(system, 0.0, Eigen::Vector2d(1.0, 0.0), 0u);
  // atol dominates the scale, so the scaled norm is the raw local error estimate.
  const double coarse = stepper.attempt(system, 1.0, 0u, 1e-16, 1e-9);
  const double fine = stepper.attempt(system, 0.5, 0u, 1e-16, 1e-9);
  EXPECT_GT(coarse, 1.0);
  EXPECT_LT(fine, coarse / 100.0);
  EXPECT_NEAR(std::log2(coarse / fine), 8.0, 1.0);
}

// Van der Pol's oscillator, μ = 2: its relaxation cycle makes the step size swing and some steps be rejected.
struct VanDerPol : GuardFree<Eigen::Vector2d> {
  static constexpr int dim = 2;
  using Vector = Eigen::Vector2d;
  Vector derivative(double, const Vector& y, Mode) const { return {y[1], 2.0 * (1.0 - y[0] * y[0]) * y[1] - y[0]}; }
};

struct StepLog {
  std::vector<double> ends;  // τ at the end of each accepted step
  template <class Stepper, class Mode>
  void on_step(const Stepper&, double, double t1, Mode) {
    ends.push_back(t1);
  }
};

struct ReferenceRun {
  std::vector<double> ends;
  int rejected = 0;
  int grown_at_limit = 0, shrunk_at_limit = 0;  // steps where the growth or shrink limit bound
};

// The documented controller (docs/numerics.md, "Integration"), written out here with pow and the published
// constants: safety 0.9, growth ≤ 5, shrink ≥ 0.2, error exponent −1/8, first step period/steps_per_period,
// no step beyond max_step_periods·period, the last step landing on t_end. Only the stepper's attempt is shared.
ReferenceRun reference_controller(const VanDerPol& system, const SolverSettings& settings, double period,
                                  double t_end) {
  Dop853<VanDerPol> stepper;
  ReferenceRun run;
  double t = 0.0, h = period / settings.steps_per_period;
  const double max_step = settings.max_step_periods * period;
  stepper.begin(system, t, Eigen::Vector2d(2.0, 0.0), 0u);
  while (t < t_end) {
    const bool last = t + h >= t_end - 1e-9 * (period / settings.steps_per_period);
    const double step = last ? t_end - t : h;
    const double error = stepper.attempt(system, step, 0u, settings.rtol, settings.atol);
    const double factor = 0.9 * std::pow(error, -1.0 / 8.0);
    if (error > 1.0) {
      run.shrunk_at_limit += factor < 0.2;
      h = step * std::max(0.2, factor);
      ++run.rejected;
      continue;
    }
    stepper.accept();
    t = last ? t_end : t + step;
    run.ends.push_back(t);
    if (last) break;
    run.grown_at_limit += factor > 5.0 && 5.0 * step < max_step;
    h = std::min(max_step, step * std::min(5.0, factor));
  }
  return run;
}

// The integrator's accepted steps against the reference's, to 6 digits: err^(−1/8) is three square roots in the
// stepper and pow here, and their last-digit difference grows along the ~120 steps and ~38 rejections (measured:
// 1.5e-8, 3.8e-7 and 3.7e-8 relative for the three runs below); another exponent or safety factor moves the
// steps by percents.
ReferenceRun expect_the_reference_steps(int steps_per_period) {
  const VanDerPol system;
  SolverSettings settings;
  settings.rtol = 1e-8;
  settings.atol = 1e-10;
  settings.steps_per_period = steps_per_period;  // the first trial step is period / steps_per_period
  const double period = 2.0, t_end = 16.0;
  const ReferenceRun reference = reference_controller(system, settings, period, t_end);
  HybridIntegrator<VanDerPol, Dop853<VanDerPol>> integrator(system, 0.0, Eigen::Vector2d(2.0, 0.0), settings, period);
  StepLog log;
  EXPECT_EQ(integrator.advance_to(t_end, log), Outcome::running);
  EXPECT_GT(reference.ends.size(), 20u);
  EXPECT_EQ(integrator.stats().rejected, reference.rejected);
  EXPECT_EQ(log.ends.size(), reference.ends.size());
  double previous = 0.0, reference_previous = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < std::min(log.ends.size(), reference.ends.size()); ++i) {
    const double h = log.ends[i] - previous, h_reference = reference.ends[i] - reference_previous;
    EXPECT_NEAR(h, h_reference, 1e-6 * h_reference) << "step " << i;
    worst = std::max(worst, std::abs(h - h_reference) / h_reference);
    previous = log.ends[i];
    reference_previous = reference.ends[i];
  }
  std::printf(
      "first step 1/%d of the period: %zu accepted steps, %d rejected (%d at the shrink limit), %d grown at "
      "the limit, largest relative step difference %.2g\n",
      steps_per_period, log.ends.size(), reference.rejected, reference.shrunk_at_limit, reference.grown_at_limit,
      worst);
  return reference;
}

TEST(Dop853, AcceptedStepsFollowTheDocumentedController) {
  EXPECT_EQ(step_safety, 0.9);
  EXPECT_EQ(step_growth_limit, 5.0);
  EXPECT_EQ(step_shrink_limit, 0.2);
  EXPECT_EQ(Dop853<VanDerPol>::error_exponent, 1.0 / 8.0);
  // A first step of 1/50 period: the error controls the steps, with rejections on the relaxation cycle.
  EXPECT_GT(expect_the_reference_steps(50).rejected, 0);
  // A tiny first step: the growth limit binds; a first step of a whole period: the shrink limit binds.
  EXPECT_GT(expect_the_reference_steps(100000).grown_at_limit, 0);
  EXPECT_GT(expect_the_reference_steps(1).shrunk_at_limit, 0);
}

// The stepper's err^(−1/8) by square roots is pow(err, −error_exponent), and error_exponent is the inverse of
// the measured order of the error estimate: halving the step divides the estimate by 2^8.
TEST(Dop853, StepFactorIsTheInverseOfTheMeasuredOrderOfItsErrorEstimate) {
  for (double error : {1e-12, 0.01, 0.5, 1.0, 3.0, 1e6})
    EXPECT_NEAR(Dop853<Oscillator>::step_factor(error), std::pow(error, -1.0 / 8.0),
                1e-14 * std::pow(error, -1.0 / 8.0))
        << error;
  Oscillator system;
  Dop853<Oscillator> stepper;
  stepper.begin(system, 0.0, Eigen::Vector2d(1.0, 0.0), 0u);
  const double coarse = stepper.attempt(system, 0.4, 0u, 1e-16, 1e-6);
  const double fine = stepper.attempt(system, 0.2, 0u, 1e-16, 1e-6);
  const double order = std::log2(coarse / fine);
  EXPECT_NEAR(order, 8.0, 0.25);
  EXPECT_NEAR(Dop853<Oscillator>::error_exponent * order, 1.0, 0.04);
}

// A ball thrown along x'' = −x (x > 1/2) that flies free (x'' = 0) once it passes x = 1/2: from (1, 0) it
// reaches the surface at τ* = π/3 with speed −sin τ* and then moves on a straight line. One guard, no
// terminal event: the crossing time and the state after it are known in closed form.
struct SpringThenFlight {
  static constexpr int dim = 2;
  using Vector = Eigen::Vector2d;
  using Mode = std::uint32_t;
  static constexpr int guard_count = 1;
  using Guards = std::array<double, 1>;
  Vector derivative(double, const Vector& y, Mode mode) const { return {y[1], positive_side(mode, 0) ? -y[0] : 0.0}; }
  void guards(double, const Vector& y, Guards& g) const { g[0] = y[0] - 0.5; }
  Mode mode_at(double, const Vector& y) const { return y[0] > 0.5 ? 1u : 0u; }
  static bool is_terminal(int) { return false; }
  static bool may_graze(const Guards&, const Guards&, const Vector&, const Vector&, double) { return false; }
};

struct SwitchTime {
  double tau = -1.0;
  std::uint32_t last_mode = 1u;
  template <class Stepper>
  void on_step(const Stepper&, double, double t1, std::uint32_t mode) {
    if (mode == 1u) tau = t1;  // the last step on the spring branch ends on the surface
    last_mode = mode;
  }
};

TEST(Dop853, LocatesAnAnalyticCrossingOnItsDenseOutput) {
  const SpringThenFlight system;
  SolverSettings settings;
  settings.rtol = 1e-12;
  settings.atol = 1e-14;
  HybridIntegrator<SpringThenFlight, Dop853<SpringThenFlight>> integrator(system, 0.0, Eigen::Vector2d(1.0, 0.0),
                                                                          settings, 2.0 * std::numbers::pi);
  SwitchTime log;
  ASSERT_EQ(integrator.advance_to(2.0, log), Outcome::running);
  const double crossing = std::numbers::pi / 3.0, speed = -std::sin(crossing);
  EXPECT_EQ(integrator.stats().events, 1);
  EXPECT_EQ(log.last_mode, 0u);
  EXPECT_NEAR(log.tau, crossing, 1e-12);
  EXPECT_NEAR(integrator.y()[0], 0.5 + speed * (2.0 - crossing), 1e-11);
  EXPECT_NEAR(integrator.y()[1], speed, 1e-11);
}

// Global error against the tolerance on a smooth problem: it falls with the tolerance and stays within
// a small multiple of it (the local control bounds each step, not the sum).
struct SmoothOscillator : GuardFree<Eigen::Vector2d> {
  static constexpr int dim = 2;
  using Vector = Eigen::Vector2d;
  Vector derivative(double, const Vector& y, Mode) const { return {y[1], -y[0]}; }
};

TEST(Dop853, GlobalErrorFollowsTheTolerance) {
  const SmoothOscillator system;
  const double span = 20.0;
  double previous = 1.0;
  for (double tol : {1e-6, 1e-8, 1e-10, 1e-12}) {
    SolverSettings settings;
    settings.rtol = tol;
    settings.atol = tol;
    settings.max_step_periods = 1.0;
    HybridIntegrator<SmoothOscillator, Dop853<SmoothOscillator>> integrator(system, 0.0, Eigen::Vector2d(1.0, 0.0),
                                                                            settings, 2.0 * std::numbers::pi);
    ASSERT_EQ(integrator.advance_to(span), Outcome::running);
    const double error = (integrator.y() - Eigen::Vector2d(std::cos(span), -std::sin(span))).norm();
    EXPECT_LT(error, 100.0 * tol) << "tol " << tol;
    EXPECT_LT(error, previous) << "tol " << tol;
    previous = error;
  }
}

// The paper's PD rotor at Ω = 0.475 on its rubbing period-5 attractor: the two adaptive pairs, each at a
// tight tolerance, give the same section points through dozens of located contact events.
TEST(Dop853, AgreesWithDopri5OnAContactOrbit) {
  SimulationSettings settings;
  settings.initial_state = State(0.435967550, -0.187428016, 0.181810204, 0.304242349);
  settings.transient_periods = 1;
  settings.min_transient_periods = 1;
  settings.section_points = 20;
  settings.samples_per_period = 0;
  settings.solver.rtol = 1e-11;
  settings.solver.atol = 1e-13;
  settings.solver.method = Method::dopri5;
  const OrbitRun reference = run_orbit(RotorParams{}, ControllerGains{}, 0.475, settings);
  settings.solver.method = Method::dop853;
  const OrbitRun run = run_orbit(RotorParams{}, ControllerGains{}, 0.475, settings);
  ASSERT_EQ(run.section.size(), reference.section.size());
  EXPECT_GT(run.stats.events, 40);
  EXPECT_EQ(run.stats.events, reference.stats.events);
  for (std::size_t k = 0; k < run.section.size(); ++k)
    EXPECT_LT((run.section[k] - reference.section[k]).cwiseAbs().maxCoeff(), 1e-8) << "section point " << k;
  EXPECT_LT(run.stats.rhs_evaluations, reference.stats.rhs_evaluations);  // the point of an 8th-order pair
}

}  // namespace
}  // namespace whirl
