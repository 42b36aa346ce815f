#include "analysis/classify.hpp"
#include "analysis/shooting.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "analysis/sweep.hpp"
#include "golden.hpp"

namespace whirl {
namespace {

SweepSettings paper_settings(int transient_cap) {
  SweepSettings settings;
  settings.simulation.transient_periods = transient_cap;
  settings.simulation.section_points = 128;
  return settings;
}

TEST(Classify, GoldenCasesAgreeInClassMultiplierAndSectionPoints) {
  int checked = 0;
  for (const golden::Case& c : golden::cases()) {
    const SpeedResult r =
        analyse_speed(RotorParams{}, golden::gains(c.controller), c.Omega, State::Zero(), paper_settings(1000));
    const std::string where = c.controller + " Ω = " + std::to_string(c.Omega);
    EXPECT_EQ(r.classification.response.label(), c.cls) << where << ": " << r.classification.evidence;
    // The default step budget (simulation.step_budget) leaves more than 20× headroom on every golden case.
    EXPECT_LT(r.stats.attempts(), default_step_budget / 20) << where;
    if (c.cls == "struck-stator") continue;
    // The reference's multipliers come from a finite-difference monodromy: agree to 1e-5.
    EXPECT_NEAR(r.classification.orbit.max_multiplier, c.max_multiplier, 1e-5) << where;
    EXPECT_LT(golden::cyclic_distance(r.classification.orbit.points, golden::points(c.controller, c.Omega)), 1e-6)
        << where;
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

// docs/numerics.md's pitfall: at Ω = 0.42 the period-1 orbit's multipliers are ≈ −0.998 ± 0.006i, so after 1,000
// periods the transient still flips sign every period and a clustering test reports period-2.
TEST(Classify, EscapesThePeriodTwoTrapAtOmega042) {
  const double Omega = 0.42;
  SimulationSettings simulation;
  simulation.transient_periods = 1000;
  simulation.section_points = 128;
  const OrbitRun run = run_orbit(RotorParams{}, ControllerGains{}, Omega, simulation);
  ASSERT_FALSE(run.settled) << "the transient must still be unsettled after 1,000 periods";
  // The trap: a plain clustering classifier at 1e-3 of the orbit size sees period-2.
  EXPECT_EQ(candidate_period(run.section, 1e-3 * 0.5), 2);
  // The classifier's Newton shooting finds the stable period-1 orbit instead.
  const Classification c = classify(RotorSystem(RotorParams{}, ControllerGains{}, Omega), run, simulation.solver);
  EXPECT_EQ(c.response.label(), "period-1") << c.evidence;
  ASSERT_FALSE(c.orbit.multipliers.empty());
  EXPECT_NEAR(c.orbit.multipliers.front().real(), -0.998, 1e-3);
  EXPECT_NEAR(std::abs(c.orbit.multipliers.front().imag()), 0.006, 1e-3);
  EXPECT_LT(golden::cyclic_distance(c.orbit.points, golden::points("pd", Omega)), 1e-6);
}

TEST(Classify, PeriodOneNearTheBifurcationIsNotOverClassified) {
  // Ω = 0.41 and 0.42 sit on the rub branch just below the Neimark–Sacker point (docs/calibration.md).
  for (double Omega : {0.41, 0.415, 0.42}) {
    const SpeedResult r = analyse_speed(RotorParams{}, ControllerGains{}, Omega, State::Zero(), paper_settings(600));
    EXPECT_EQ(r.classification.response.label(), "period-1") << "Ω = " << Omega << ": " << r.classification.evidence;
  }
}

TEST(Classify, QuasiPeriodicAboveTheNeimarkSackerPointHasAZeroExponent) {
  const SpeedResult r = analyse_speed(RotorParams{}, ControllerGains{}, 0.44, State::Zero(), paper_settings(1000));
  EXPECT_EQ(r.classification.response.label(), "quasi-periodic") << r.classification.evidence;
  EXPECT_LT(std::abs(r.classification.lyapunov * 2 * M_PI / 0.44), 0.01);
}

TEST(Classify, StableUnderHalvingTheTolerances) {
  for (double Omega : {0.42, 0.44, 0.475, 0.55}) {
    SweepSettings coarse = paper_settings(1000), fine = paper_settings(1000);
    fine.classify.candidate_tol /= 2;
    fine.classify.loose_candidate_tol /= 2;
    fine.simulation.settle_tol /= 2;
    fine.simulation.solver.rtol /= 2;
    fine.simulation.solver.atol /= 2;
    const auto a = analyse_speed(RotorParams{}, ControllerGains{}, Omega, State::Zero(), coarse);
    const auto b = analyse_speed(RotorParams{}, ControllerGains{}, Omega, State::Zero(), fine);
    EXPECT_EQ(a.classification.response, b.classification.response) << "Ω = " << Omega;
  }
}

TEST(Classify, CandidatePeriodIsTheSmallestRepeat) {
  std::vector<State> points;
  for (int k = 0; k < 40; ++k) points.push_back(State(k % 3 == 0 ? 1.0 : 0.2 * (k % 3), 0, 0, 0));
  EXPECT_EQ(candidate_period(points, 1e-9), 3);
  points[20][0] += 1e-6;
  EXPECT_EQ(candidate_period(points, 1e-9), 0);
  EXPECT_EQ(candidate_period(points, 1e-5), 3);
}

// The documented limits (docs/numerics.md, Method table), each on both sides: a candidate repeats when the
// section points agree to strictly less than candidate_tol; an orbit is accepted when its largest multiplier
// modulus is strictly below 1; the motion is chaotic strictly above chaos_threshold, and an estimate within a
// factor 2 of the threshold (exclusive) is undecided and extended.
TEST(Classify, CandidateRepeatsOnlyStrictlyWithinItsTolerance) {
  std::vector<State> points;
  for (int k = 0; k < 40; ++k) points.push_back(State(k % 2 ? 1.0 : 0.5, 0, 0, 0));
  points[20][0] += 0.25;  // binary-exact: |P_{k+n} − P_k| is 0.25 exactly wherever point 20 is involved
  EXPECT_EQ(candidate_period(points, 0.25), 0);                       // at the tolerance: no repeat
  EXPECT_EQ(candidate_period(points, std::nextafter(0.25, 1.0)), 2);  // just beyond it: period 2
  EXPECT_EQ(candidate_period(points, std::nextafter(0.25, 0.0)), 0);
}

TEST(Classify, AnOrbitIsStableOnlyWithItsLargestMultiplierStrictlyBelowOne) {
  PeriodicOrbit orbit;
  orbit.converged = true;
  orbit.max_multiplier = std::nextafter(1.0, 0.0);
  EXPECT_TRUE(orbit.stable());
  orbit.max_multiplier = 1.0;  // on the unit circle: not stable
  EXPECT_FALSE(orbit.stable());
  orbit.max_multiplier = std::nextafter(1.0, 2.0);
  EXPECT_FALSE(orbit.stable());
  orbit.max_multiplier = 0.5;
  orbit.converged = false;  // an orbit Newton did not converge on is never stable
  EXPECT_FALSE(orbit.stable());
}

TEST(Classify, ChaoticStrictlyAboveTheThresholdAndUndecidedWithinAFactorTwo) {
  const double threshold = ClassifySettings{}.chaos_threshold;
  EXPECT_EQ(threshold, 0.01);
  EXPECT_FALSE(chaotic_exponent(threshold, threshold));  // equal: quasi-periodic
  EXPECT_TRUE(chaotic_exponent(std::nextafter(threshold, 1.0), threshold));
  EXPECT_FALSE(chaotic_exponent(std::nextafter(threshold, 0.0), threshold));
  EXPECT_FALSE(chaotic_exponent(0.0, threshold));  // a torus: zero exponent
  EXPECT_FALSE(undecided_against(0.5 * threshold, threshold));
  EXPECT_TRUE(undecided_against(std::nextafter(0.5 * threshold, 1.0), threshold));
  EXPECT_TRUE(undecided_against(std::nextafter(2.0 * threshold, 0.0), threshold));
  EXPECT_FALSE(undecided_against(2.0 * threshold, threshold));
  EXPECT_FALSE(undecided_against(threshold, std::nan("")));  // no threshold decides nothing
}

// A record sitting exactly on a period-1 orbit: the strongest evidence a section can give that the orbit is
// the attractor. Only the orbit's multipliers can tell that it is not (the record would leave it later).
OrbitRun record_on(const State& point, double Omega, int count) {
  OrbitRun run;
  run.Omega = Omega;
  for (int k = 0; k < count; ++k) {
    run.section.push_back(point);
    run.section_tau.push_back(2 * M_PI * (1000 + k) / Omega);
  }
  run.transient_periods = 1000;
  run.settled = true;
  run.settled_period = 1;
  return run;
}

TEST(Classify, RejectsAnUnstableOrbitEvenWhenTheRecordSitsOnIt) {
  // Past the Neimark–Sacker point (0.42497, docs/calibration.md) the period-1 orbit lives on, unstable.
  const SolverSettings solver;
  const State near = golden::points("pd", 0.42).front();
  for (const double Omega : {0.42, 0.44}) {
    const RotorSystem system(RotorParams{}, ControllerGains{}, Omega);
    const double tau0 = 2 * M_PI * 1063 / Omega;  // the record's last section time, 1000 + 64 − 1 periods
    const PeriodicOrbit orbit = shoot_periodic_orbit(system, tau0, near, 1, solver);
    ASSERT_TRUE(orbit.converged) << "Ω = " << Omega;
    const OrbitRun run = record_on(orbit.points.front(), Omega, 64);
    ASSERT_TRUE(approaches(run.section, orbit)) << "the record is on the orbit: only stability can decide";
    Classification c;
    const bool decided = classify_periodic(system, run, solver, ClassifySettings{}, c);
    if (Omega == 0.42) {
      ASSERT_LT(orbit.max_multiplier, 1.0);
      EXPECT_TRUE(decided);
      EXPECT_EQ(c.response.label(), "period-1") << c.evidence;
    } else {
      ASSERT_GT(orbit.max_multiplier, 1.0) << "the orbit at 0.44 must be the unstable continuation";
      EXPECT_FALSE(decided) << "an unstable orbit was accepted: " << c.evidence;
      EXPECT_FALSE(c.response.synchronous());
    }
  }
}

TEST(Classify, StruckAndDivergedRunsAreClassifiedWithoutShooting) {
  const RotorSystem system(RotorParams{}, ControllerGains{}, 0.55);
  OrbitRun run;
  run.outcome = Outcome::struck_stator;
  run.end_tau = 25.6;
  Classification c;
  EXPECT_TRUE(classify_periodic(system, run, SolverSettings{}, ClassifySettings{}, c));
  EXPECT_EQ(c.response.label(), "struck-stator");
  EXPECT_NE(c.evidence.find("τ = 25.6"), std::string::npos) << c.evidence;
  EXPECT_EQ(c.stats.steps, 0);
  run.outcome = Outcome::diverged;
  EXPECT_TRUE(classify_periodic(system, run, SolverSettings{}, ClassifySettings{}, c));
  EXPECT_EQ(c.response.label(), "diverged");
}

// A running orbit always carries section points (the stroboscope records them); one without is a bug.
TEST(ClassifyDeathTest, ARunningOrbitWithoutSectionPointsIsABrokenInvariant) {
  const RotorSystem system(RotorParams{}, ControllerGains{}, 0.55);
  OrbitRun run;
  run.outcome = Outcome::running;
  Classification c;
  EXPECT_DEATH(classify_periodic(system, run, SolverSettings{}, ClassifySettings{}, c),
               "internal error .*a running orbit needs section points");
}

TEST(ResponseClass, LabelsRoundTrip) {
  for (const char* label :
       {"period-1", "period-16", "quasi-periodic", "chaotic", "struck-stator", "diverged", "unresolved"})
    EXPECT_EQ(parse_response_class(label).label(), label);
  EXPECT_TRUE(parse_response_class("synchronous").synchronous());
  EXPECT_THROW(parse_response_class("period-x"), std::invalid_argument);
  // Only the labels label() writes: n ≥ 1 in plain digits (the study's paper classes are read with this).
  for (const char* bad :
       {"period-", "period-0", "period-03", "period-+3", "period- 3", "period-3x", "period-99999999999"})
    EXPECT_THROW(parse_response_class(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace whirl
