#include "integrate/hybrid_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "integrate/dop853.hpp"
#include "integrate/dopri5.hpp"
#include "integrate/observers.hpp"
#include "integrate/rk4.hpp"
#include "model/rotor_system.hpp"

namespace whirl {
namespace {

// Records, for every accepted step, its end time, its branch and the penetration at its end.
struct StepLog {
  const RotorParams& rotor;
  std::vector<double> t1, epsilon;
  std::vector<RotorSystem::Mode> mode;
  template <class Stepper>
  void on_step(const Stepper& stepper, double, double t_end, RotorSystem::Mode m) {
    t1.push_back(t_end);
    mode.push_back(m);
    epsilon.push_back(penetration(rotor, stepper.dense(1.0)));
  }
};

// Counts steps whose branch disagrees with the sign of ε at the step's midpoint.
struct MidpointCheck {
  const RotorParams& rotor;
  int mismatches = 0, steps = 0;
  template <class Stepper>
  void on_step(const Stepper& stepper, double, double, RotorSystem::Mode m) {
    ++steps;
    if ((penetration(rotor, stepper.dense(0.5)) > 0) != RotorSystem::in_contact(m)) ++mismatches;
  }
};

// PD with the paper's parameters at Ω = 0.475, on its period-5 attractor (a golden section point):
// intermittent contact with the auxiliary bearing.
template <class Stepper>
void expect_events_on_the_surface(const SolverSettings& settings) {
  RotorParams rotor;
  ControllerGains pd;
  const double Omega = 0.475, period = 2 * std::numbers::pi / Omega;
  const RotorSystem system(rotor, pd, Omega);
  const State on_attractor(0.435967550, -0.187428016, 0.181810204, 0.304242349);
  HybridIntegrator<RotorSystem, Stepper> integrator(system, 0.0, on_attractor, settings, period);
  StepLog log{rotor, {}, {}, {}};
  ASSERT_EQ(integrator.advance_to(40 * period, log), Outcome::running);
  int switches = 0;
  for (size_t i = 0; i + 1 < log.mode.size(); ++i) {
    const bool before = RotorSystem::in_contact(log.mode[i]);
    const bool after = RotorSystem::in_contact(log.mode[i + 1]);
    if (before == after) continue;
    ++switches;
    // The step before a switch ends on ε = 0: |ε| ≤ |ε'| · 1e-12 with |ε'| < 1.
    EXPECT_LT(std::abs(log.epsilon[i]), 1e-12) << "switch at τ = " << log.t1[i];
  }
  EXPECT_GT(switches, 4);
  EXPECT_EQ(switches, integrator.stats().events);
  EXPECT_DOUBLE_EQ(integrator.t(), 40 * period);  // the requested time is hit exactly
}

TEST(HybridIntegrator, LocatesContactOnsetAndReleaseAdaptive) {
  expect_events_on_the_surface<Dopri5<RotorSystem>>(SolverSettings{});
}

TEST(HybridIntegrator, LocatesContactOnsetAndReleaseFixedStep) {
  SolverSettings settings;
  settings.method = Method::rk4;
  expect_events_on_the_surface<Rk4<RotorSystem>>(settings);
}

TEST(HybridIntegrator, StepsOnTheBranchItStartedOn) {
  // Within a step the contact branch never changes: every step's branch matches the sign of ε at its
  // midpoint (up to the located surface).
  RotorParams rotor;
  ControllerGains pd;
  const double Omega = 0.45, period = 2 * std::numbers::pi / Omega;
  const RotorSystem system(rotor, pd, Omega);
  HybridIntegrator<RotorSystem, Dopri5<RotorSystem>> integrator(system, 0.0, State::Zero(), SolverSettings{}, period);
  MidpointCheck check{rotor};
  integrator.advance_to(30 * period, check);
  EXPECT_GT(check.steps, 100);
  EXPECT_EQ(check.mismatches, 0);
}

// Samples every accepted step at 63 interior points and counts those whose side of the contact surface
// disagrees with the step's branch (a missed graze); keeps the largest radius of the samples and of the
// quarter points alone (what the contact statistics once sampled at every step).
struct FineSampler {
  const RotorParams& rotor;
  int mismatches = 0, steps = 0;
  double max_radius = 0.0, quarter_max_radius = 0.0;
  template <class Stepper>
  void on_step(const Stepper& stepper, double, double, RotorSystem::Mode m) {
    ++steps;
    for (int i = 1; i <= 64; ++i) {
      const State y = stepper.dense(i / 64.0);
      max_radius = std::max(max_radius, radius(y));
      if (i % 16 == 0) quarter_max_radius = std::max(quarter_max_radius, radius(y));
      if (i < 64 && std::abs(penetration(rotor, y)) > 1e-9 && (penetration(rotor, y) > 0) != RotorSystem::in_contact(m))
        ++mismatches;
    }
  }
};

// DOP853 takes 20–40 steps per forcing period, so a step can carry the rotor through a brief touch of the
// auxiliary bearing and out again; the integrator looks inside only the steps whose radius turns towards
// the surface within reach of it. On PD's intermittent-contact speeds (period-1 with contact, quasi-
// periodic and period-5) no step may hide a touch. The contact statistics look inside only the steps whose
// radius turns (a maximum) and locate it there: at or above 64 samples per step, by no more than such a
// sampling can miss (≈ (1/128)² of a step's curvature), and well above the quarter points.
TEST(HybridIntegrator, Dop853MissesNoGrazeAndNoRadiusMaximum) {
  RotorParams rotor;
  ControllerGains pd;
  SolverSettings settings;
  settings.method = Method::dop853;
  for (const double Omega : {0.35, 0.40, 0.44, 0.46, 0.475}) {
    const double period = 2 * std::numbers::pi / Omega;
    const RotorSystem system(rotor, pd, Omega);
    HybridIntegrator<RotorSystem, Dop853<RotorSystem>> integrator(system, 0.0, State::Zero(), settings, period);
    FineSampler fine{rotor};
    ContactStatistics contact;
    ObserverSet both(fine, contact);
    ASSERT_EQ(integrator.advance_to(150 * period, both), Outcome::running) << "Ω = " << Omega;
    EXPECT_GT(fine.steps, 150 * 15) << "Ω = " << Omega;
    EXPECT_EQ(fine.mismatches, 0) << "Ω = " << Omega;
    EXPECT_GE(contact.max_radius(), fine.max_radius - 1e-12) << "Ω = " << Omega;
    EXPECT_LT(contact.max_radius(), fine.max_radius + 5e-7) << "Ω = " << Omega;
    EXPECT_GE(contact.max_radius(), fine.quarter_max_radius) << "Ω = " << Omega;
    if (Omega > 0.42) {
      EXPECT_GT(integrator.stats().events, 20) << "Ω = " << Omega;
    }
  }
}

TEST(HybridIntegrator, ClassifiesStrikesAndNonFiniteStarts) {
  RotorParams rotor;
  ControllerGains pd;
  const RotorSystem system(rotor, pd, 0.5);
  HybridIntegrator<RotorSystem, Dopri5<RotorSystem>> on_face(system, 0.0, State(0.99, 0, 0, 0), SolverSettings{}, 12.0);
  EXPECT_EQ(on_face.outcome(), Outcome::struck_stator);
  EXPECT_EQ(on_face.end_tau(), 0.0);
  HybridIntegrator<RotorSystem, Dopri5<RotorSystem>> nan_start(system, 0.0, State(NAN, 0, 0, 0), SolverSettings{},
                                                               12.0);
  EXPECT_EQ(nan_start.outcome(), Outcome::diverged);
  EXPECT_EQ(nan_start.advance_to(10.0), Outcome::diverged);
  // Thrown outward fast: the pole-face guard ends the run on |x| = 0.98, no NaN ever appears.
  HybridIntegrator<RotorSystem, Dopri5<RotorSystem>> thrown(system, 0.0, State(0.0, 0.0, 3.0, 0.0), SolverSettings{},
                                                            12.0);
  EXPECT_EQ(thrown.advance_to(50.0), Outcome::struck_stator);
  EXPECT_NEAR(thrown.y()[0], pole_face_limit, 1e-12);
  EXPECT_TRUE(thrown.y().allFinite());
  EXPECT_GT(thrown.end_tau(), 0.0);
  EXPECT_LT(thrown.end_tau(), 50.0);
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

// Records each step's end time, branch and guard values.
struct ClipLog {
  const RotorSystem& system;
  std::vector<double> t1;
  std::vector<RotorSystem::Mode> mode;
  std::vector<RotorSystem::Guards> guards;
  template <class Stepper>
  void on_step(const Stepper& stepper, double, double t_end, RotorSystem::Mode m) {
    t1.push_back(t_end);
    mode.push_back(m);
    guards.emplace_back();
    system.guards(t_end, stepper.dense(1.0), guards.back());
  }
};

// With amplifier saturation, coil currents that reach 0 or i_max switch branch at located events: the
// step before each switch ends with that coil current on its clip point.
TEST(HybridIntegrator, LocatesAmplifierClipPoints) {
  RotorParams rotor;
  rotor.saturation = {true, 1.4};  // at Ω = 0.35 the coils clip every period (whirl orbit … --set)
  ControllerGains pd;
  const double Omega = 0.35, period = 2 * std::numbers::pi / Omega;
  const RotorSystem system(rotor, pd, Omega);
  HybridIntegrator<RotorSystem, Dopri5<RotorSystem>> integrator(system, 0.0, State::Zero(), SolverSettings{}, period);
  ClipLog log{system, {}, {}, {}};
  ASSERT_EQ(integrator.advance_to(20 * period, log), Outcome::running);
  int clip_switches = 0;
  for (std::size_t i = 0; i + 1 < log.mode.size(); ++i) {
    const auto changed = log.mode[i] ^ log.mode[i + 1];
    for (int j = 1; j < RotorSystem::first_pole_guard; ++j) {
      if (!((changed >> j) & 1u)) continue;
      ++clip_switches;
      EXPECT_LT(std::abs(log.guards[i][j]), 1e-10) << "coil guard " << j << " at τ = " << log.t1[i];
    }
  }
  EXPECT_GT(clip_switches, 4);
}

// A step budget ends the integration cleanly where it ran out: no exception, no hang, a finite state and
// exactly the budgeted number of attempts.
TEST(HybridIntegrator, StopsCleanlyWhenItsStepBudgetRunsOut) {
  const double Omega = 0.45, period = 2 * std::numbers::pi / Omega;
  const RotorSystem system(RotorParams{}, ControllerGains{}, Omega);
  SolverSettings settings;
  settings.step_budget = 25;
  HybridIntegrator<RotorSystem, Dopri5<RotorSystem>> integrator(system, 0.0, State::Zero(), settings, period);
  EXPECT_EQ(integrator.advance_to(100 * period), Outcome::step_budget_exhausted);
  EXPECT_EQ(integrator.stats().attempts(), 25);
  EXPECT_LT(integrator.t(), 100 * period);
  EXPECT_EQ(integrator.end_tau(), integrator.t());
  EXPECT_TRUE(integrator.y().allFinite());
  // Asking again does not move it on.
  EXPECT_EQ(integrator.advance_to(200 * period), Outcome::step_budget_exhausted);
  EXPECT_EQ(integrator.stats().attempts(), 25);
  settings.step_budget = 0;
  HybridIntegrator<RotorSystem, Rk4<RotorSystem>> none(system, 0.0, State::Zero(), settings, period);
  EXPECT_EQ(none.advance_to(period), Outcome::step_budget_exhausted);
  EXPECT_EQ(none.t(), 0.0);
}

}  // namespace
}  // namespace whirl
