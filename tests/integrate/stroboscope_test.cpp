#include "integrate/stroboscope.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "integrate/dopri5.hpp"
#include "integrate/hybrid_integrator.hpp"
#include "model/rotor_system.hpp"

namespace whirl {
namespace {

// Steady radius of the linearised rotor, docs/model.md: UΩ²/√((k − Ω²)² + (dΩ)²), k = p − 1 − α/2.
double linear_radius(const RotorParams& rotor, const ControllerGains& pd, double Omega) {
  const double k = linear_stiffness(rotor, pd.p);
  return rotor.U * Omega * Omega / std::hypot(k - Omega * Omega, pd.d * Omega);
}

TEST(Stroboscope, LinearLimitMatchesTheAnalyticResponse) {
  for (double alpha : {0.0, 0.15}) {
    RotorParams rotor;
    rotor.U = 2e-5;  // orbit radii ≤ 3e-4: the magnets' cubic terms are below 1e-5 relative
    rotor.alpha = alpha;
    ControllerGains pd;
    SimulationSettings settings;
    settings.transient_periods = 5000;
    settings.settle_tol = 1e-16;
    settings.section_points = 4;
    settings.samples_per_period = 0;
    settings.solver.rtol = 1e-12;
    settings.solver.atol = 1e-16;
    for (double Omega : {0.2, 0.35, 0.43, 0.8, 1.5}) {
      const OrbitRun run = run_orbit(rotor, pd, Omega, settings);
      ASSERT_EQ(run.outcome, Outcome::running);
      ASSERT_EQ(run.section.size(), 4u);
      const double expected = linear_radius(rotor, pd, Omega);
      for (const State& s : run.section)
        EXPECT_NEAR(radius(s) / expected, 1.0, 1e-4) << "α = " << alpha << ", Ω = " << Omega;
    }
  }
}

// Potential of one magnet pair with PD gain p and d = 0: V(q) = ¼ [A(1+q) + B(1−q)], dV/dq = F1 − F2,
// with A(u) = B(u) = p² u + 2p(1−p) ln u − (1−p)²/u.
double magnet_pair_potential(double p, double q) {
  const double s = 1.0 - p;
  auto A = [&](double u) { return p * p * u + 2.0 * p * s * std::log(u) - s * s / u; };
  return 0.25 * (A(1.0 + q) + A(1.0 - q));
}

double energy(const RotorParams& rotor, double p, const State& s) {
  const double epsilon = std::max(0.0, radius(s) - rotor.clearance);
  return 0.5 * (s[2] * s[2] + s[3] * s[3]) + magnet_pair_potential(p, s[0]) + magnet_pair_potential(p, s[1]) +
         0.5 * rotor.Kc * epsilon * epsilon;
}

TEST(Stroboscope, ConservativeLimitConservesEnergyThroughContact) {
  RotorParams rotor;
  rotor.U = 0.0;
  rotor.mu = 0.0;
  rotor.alpha = 0.0;
  ControllerGains pd;
  pd.d = 0.0;
  const double Omega = 0.5, period = 2 * std::numbers::pi / Omega;
  const RotorSystem system(rotor, pd, Omega);
  SolverSettings settings;
  settings.rtol = 1e-13;
  settings.atol = 1e-15;
  const State start(0.2, 0.1, 0.35, -0.25);
  HybridIntegrator<RotorSystem, Dopri5<RotorSystem>> integrator(system, 0.0, start, settings, period);
  const double E0 = energy(rotor, pd.p, start);
  double worst = 0.0;
  for (int k = 1; k <= 100; ++k) {
    ASSERT_EQ(integrator.advance_to(k * period), Outcome::running);
    worst = std::max(worst, std::abs(energy(rotor, pd.p, integrator.y()) - E0));
  }
  EXPECT_GT(integrator.stats().events, 20) << "the trajectory must touch the auxiliary bearing";
  EXPECT_LT(worst, 1e-8) << "E0 = " << E0;
}

// Section point after a few periods with contact, fixed-step RK4 at N steps per period.
State rk4_point(int steps_per_period, bool locate_events) {
  RotorParams rotor;
  ControllerGains pd;
  SimulationSettings settings;
  settings.initial_state = State(0.3, -0.1, 0.2, 0.25);
  settings.transient_periods = 6;
  settings.settle_tol = 0.0;
  settings.section_points = 1;
  settings.samples_per_period = 0;
  settings.solver.method = Method::rk4;
  settings.solver.steps_per_period = steps_per_period;
  settings.solver.locate_events = locate_events;
  const OrbitRun run = run_orbit(rotor, pd, 0.45, settings);
  EXPECT_EQ(run.outcome, Outcome::running);
  return run.section.at(0);
}

TEST(ContactEvents, KeepFourthOrderThroughContact) {
  const State reference = rk4_point(25600, true);
  double previous = 0.0;
  std::vector<double> orders;
  for (int n : {100, 200, 400, 800}) {
    const double error = (rk4_point(n, true) - reference).cwiseAbs().maxCoeff();
    if (previous > 0.0) orders.push_back(std::log2(previous / error));
    previous = error;
  }
  for (double order : orders) EXPECT_GT(order, 3.6);
  // Stepping across ε = 0 without locating it loses the order: the same test fails without events.
  const State reference_plain = rk4_point(25600, false);
  const double e1 = (rk4_point(400, false) - reference_plain).cwiseAbs().maxCoeff();
  const double e2 = (rk4_point(800, false) - reference_plain).cwiseAbs().maxCoeff();
  EXPECT_LT(std::log2(e1 / e2), 3.0);
}

TEST(Stroboscope, SettleTestEndsThePeriodOneTransientEarly) {
  RotorParams rotor;
  ControllerGains pd;
  SimulationSettings settings;
  settings.section_points = 8;
  const OrbitRun run = run_orbit(rotor, pd, 0.35, settings);
  EXPECT_TRUE(run.settled);
  EXPECT_EQ(run.settled_period, 1);
  EXPECT_LT(run.transient_periods, settings.transient_periods);
  EXPECT_EQ(run.section.size(), 8u);
  EXPECT_EQ(run.series.size(), 8u * settings.samples_per_period);
  EXPECT_DOUBLE_EQ(run.section_tau[0], section_time(0.35, 0.0, run.transient_periods + 1));
  EXPECT_EQ(run.contact_fraction, 0.0);  // PD at 0.35 is contact-free (docs/calibration.md)
  EXPECT_LT(run.max_radius, rotor.clearance);
}

TEST(Stroboscope, RepeatingPeriodFindsTheSmallestPeriod) {
  std::vector<State> points;
  for (int k = 0; k < 30; ++k) points.push_back(State(std::cos(2 * std::numbers::pi * k / 5), 0, 0, 0));
  EXPECT_EQ(repeating_period(points, 1e-12), 5);
  points.push_back(State(7, 0, 0, 0));
  EXPECT_EQ(repeating_period(points, 1e-12), 0);
}

// Golden cases from an independent implementation (tests/golden).
struct GoldenPoint {
  std::string controller;
  double Omega;
  std::string cls;
  State point;
};

std::vector<GoldenPoint> golden_points() {
  std::ifstream in(std::string(WHIRL_SOURCE_DIR) + "/tests/golden/section-points.csv");
  std::vector<GoldenPoint> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string c, omega, cls, transient, k, x, y, vx, vy;
    std::getline(fields, c, ',');
    std::getline(fields, omega, ',');
    std::getline(fields, cls, ',');
    std::getline(fields, transient, ',');
    std::getline(fields, k, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    std::getline(fields, vx, ',');
    std::getline(fields, vy, ',');
    rows.push_back({c, std::stod(omega), cls, State(std::stod(x), std::stod(y), std::stod(vx), std::stod(vy))});
  }
  return rows;
}

ControllerGains golden_gains(const std::string& name) {
  if (name == "pd") return ControllerGains{};
  return ControllerGains{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045};
}

TEST(Stroboscope, SettledPeriodOneAttractorsMatchTheGoldenPoints) {
  // The strongly attracting period-1 cases settle directly; Ω = 0.42 (|multiplier| 0.998) needs Newton
  // shooting and is checked by the analysis tests.
  SimulationSettings settings;
  settings.settle_tol = 1e-11;
  settings.section_points = 2;
  settings.samples_per_period = 0;
  int checked = 0;
  for (const GoldenPoint& g : golden_points()) {
    if (g.cls != "period-1" || std::abs(g.Omega - 0.42) < 1e-9) continue;
    const OrbitRun run = run_orbit(RotorParams{}, golden_gains(g.controller), g.Omega, settings);
    ASSERT_TRUE(run.settled) << g.controller << " Ω = " << g.Omega;
    EXPECT_LT((run.section[0] - g.point).cwiseAbs().maxCoeff(), 1e-6) << g.controller << " Ω = " << g.Omega;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

TEST(Stroboscope, StrikeTimeMatchesTheGoldenCase) {
  // tvs, Ω = 1.2 from rest: the reference reports τ = 6.23083 = 952 h, the end of its first fixed RK4
  // step (h = 2π/(800 Ω)) past |x| or |y| = 0.98. We locate the crossing itself: it lies inside that step.
  SimulationSettings settings;
  const OrbitRun run = run_orbit(RotorParams{}, golden_gains("tvs"), 1.2, settings);
  const double h = 2 * std::numbers::pi / (800 * 1.2);
  EXPECT_EQ(run.outcome, Outcome::struck_stator);
  EXPECT_LE(run.end_tau, 6.23083 + 1e-5);
  EXPECT_GT(run.end_tau, 6.23083 - h);
  EXPECT_TRUE(run.section.empty());
}

// The cloud settle test as run() applies it: the first k (1-based count of points) after which
// cloud_settled() has held for cloud_hold consecutive points, or 0.
template <class Next>
int cloud_settle_count(Next next, int count, double tol) {
  std::vector<State> recent;
  int passes = 0;
  for (int k = 1; k <= count; ++k) {
    if (static_cast<int>(recent.size()) == 2 * cloud_window) recent.erase(recent.begin());
    recent.push_back(next());
    passes = cloud_settled(recent, tol) ? passes + 1 : 0;
    if (passes >= cloud_hold) return k;
  }
  return 0;
}

// Stroboscopic samples of a two-frequency motion, the forcing at Ω and a free whirl at ω: the section points
// P_k = C + R (cos 2πρk, sin 2πρk, …) with ρ = ω/Ω irrational lie on an invariant circle (a torus of the flow).
State torus_point(long k, double radius_scale) {
  const double rho = (std::sqrt(5.0) - 1.0) / 2.0;  // golden mean: the most irrational rotation
  const double a = 2.0 * std::numbers::pi * rho * static_cast<double>(k);
  const double R = 0.3 * radius_scale;
  // A second harmonic so that the circle is not a plain ellipse.
  return State(0.1 + R * std::cos(a) + 0.05 * std::cos(2 * a), -0.2 + R * std::sin(a), -R * std::sin(a),
               R * std::cos(a) - 0.1 * std::sin(2 * a));
}

TEST(CloudSettle, WeightedStatisticsOfATorusAreItsExactMeanAndSpread) {
  // Over the circle the mean is C and the spread of x is √(R²/2 + 0.05²/2) exactly; the bump-weighted
  // average of 128 points reaches the mean to 1e-9 and the spread to 1e-7, where the plain mean is off by 5e-4.
  std::vector<State> points;
  for (long k = 0; k < cloud_window; ++k) points.push_back(torus_point(k, 1.0));
  const CloudStatistics stats = cloud_statistics(points.data(), cloud_window);
  EXPECT_NEAR(stats.mean[0], 0.1, 1e-9);
  EXPECT_NEAR(stats.mean[1], -0.2, 1e-9);
  EXPECT_NEAR(stats.mean[2], 0.0, 1e-9);
  EXPECT_NEAR(stats.spread[0], std::sqrt(0.3 * 0.3 / 2 + 0.05 * 0.05 / 2), 1e-7);
  EXPECT_NEAR(stats.spread[1], 0.3 / std::sqrt(2.0), 1e-7);
  State plain = State::Zero();
  for (const State& p : points) plain += p / cloud_window;
  EXPECT_GT(std::abs(plain[0] - 0.1), 1e-5) << "the bump weight is what makes 128 points enough";
}

TEST(CloudSettle, ATorusPassesOnceItsRadialTransientHasDecayed) {
  // The radius approaches the circle as 1 + 0.5·0.97^k. The windows' weights centre on k − 192 and k − 64,
  // so their spreads differ by about 0.5·0.97^(k−192)·(R/√2) against a spread norm of about √2·R: below
  // tol = 1e-3 from k ≈ 373 on, and the test passes 32 periods later, at k ≈ 405.
  long k = 0;
  const int settled = cloud_settle_count(
      [&]() {
        ++k;
        return torus_point(k, 1.0 + 0.5 * std::pow(0.97, k));
      },
      2000, 1e-3);
  EXPECT_GT(settled, 380);
  EXPECT_LT(settled, 440);
  // An exact torus passes at the first possible point, 2 windows plus the hold.
  k = 0;
  EXPECT_EQ(cloud_settle_count([&]() { return torus_point(++k, 1.0); }, 2000, 1e-6), 2 * cloud_window + cloud_hold - 1);
}

TEST(CloudSettle, AWeaklyDampedSpiralOntoAFixedPointDoesNotPass) {
  // The linear map P → r·R(θ)·P: the spread shrinks by r^128 per window. Even at r = 0.9999 (the
  // amplitude falls by only 10% in 1,000 periods) that is 1.3%, far above tol = 1e-3.
  for (double r : {0.99, 0.999, 0.9999}) {
    State p(0.3, 0.0, 0.0, 0.2);
    const double c = std::cos(0.7), s = std::sin(0.7), c2 = std::cos(2.1), s2 = std::sin(2.1);
    auto next = [&]() {
      p = r * State(c * p[0] - s * p[1], s * p[0] + c * p[1], c2 * p[2] - s2 * p[3], s2 * p[2] + c2 * p[3]);
      return State(p + State(0.05, 0.1, 0.0, 0.0));
    };
    EXPECT_EQ(cloud_settle_count(next, 1000, 1e-3), 0) << "r = " << r;
  }
}

TEST(CloudSettle, AChaoticAttractorDoesNotPass) {
  // The Hénon map (a = 1.4, b = 0.3) and the logistic map at r = 4: the windows' statistics fluctuate as
  // 1/√W. A single comparison does dip below tol = 1e-3 by chance (to 8e-5 for Hénon within these 20,000
  // iterations); the hold is what keeps chaos out: the largest of 32 consecutive comparisons never falls
  // below 4.5e-3 (Hénon) or 1.3e-2 (logistic).
  State henon(0.1, 0.1, 0.0, 0.0);
  auto next_henon = [&]() {
    henon = State(1.0 - 1.4 * henon[0] * henon[0] + henon[1], 0.3 * henon[0], 0.0, 0.0);
    return henon;
  };
  EXPECT_EQ(cloud_settle_count(next_henon, 20000, 1e-3), 0);
  double x = 0.1234;
  auto next_logistic = [&]() {
    x = 4.0 * x * (1.0 - x);
    return State(x, 0.0, 0.0, 0.0);
  };
  EXPECT_EQ(cloud_settle_count(next_logistic, 20000, 1e-3), 0);
}

TEST(CloudSettle, AChaoticTransientDoesNotPassBeforeItEnds) {
  // The logistic map at r = 3.8285, just inside its period-3 window: from most starts it wanders
  // chaotically for 150–500 iterations before it is caught by the stable period-3 orbit. The test may
  // pass only on the caught orbit: every point of the two windows then repeats after 3.
  for (int start = 1; start < 20; ++start) {
    double x = start / 20.0 + 0.0123;
    std::vector<double> history;
    auto next = [&]() {
      x = 3.8285 * x * (1.0 - x);
      history.push_back(x);
      return State(x, 0.0, 0.0, 0.0);
    };
    const int settled = cloud_settle_count(next, 5000, 1e-3);
    ASSERT_GT(settled, 0) << "start " << start;
    const int size = static_cast<int>(history.size());
    for (int i = size - 2 * cloud_window; i < size; ++i)
      ASSERT_LT(std::abs(history[i] - history[i - 3]), 1e-2) << "start " << start << ", point " << i;
  }
}

TEST(CloudSettle, TheRotorAtAQuasiPeriodicSpeedSettlesOnItsTorus) {
  // The paper's PD rotor at Ω = 0.46 is quasi-periodic (docs/numerics.md). From rest the cloud test ends
  // the transient well before the 1,000-period cap, and the recorded cloud has the statistics of the one
  // recorded after a 2,000-period transient, to 1e-2 of its spread.
  SimulationSettings settings;
  settings.section_points = 2 * cloud_window;
  settings.samples_per_period = 0;
  settings.settle_cloud_tol = 1e-3;
  const OrbitRun early = run_orbit(RotorParams{}, ControllerGains{}, 0.46, settings);
  ASSERT_EQ(early.outcome, Outcome::running);
  EXPECT_TRUE(early.settled);
  EXPECT_EQ(early.settled_period, 0);
  EXPECT_LT(early.transient_periods, 700);
  settings.settle_cloud_tol = 0.0;
  settings.transient_periods = 2000;
  const OrbitRun late = run_orbit(RotorParams{}, ControllerGains{}, 0.46, settings);
  ASSERT_FALSE(late.settled);
  const CloudStatistics a = cloud_statistics(early.section.data(), 2 * cloud_window);
  const CloudStatistics b = cloud_statistics(late.section.data(), 2 * cloud_window);
  EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), 1e-2 * b.spread.norm());
  EXPECT_LT((a.spread - b.spread).cwiseAbs().maxCoeff(), 1e-2 * b.spread.norm());
  EXPECT_GT(b.spread.norm(), 0.05) << "a torus, not a fixed point";
}

}  // namespace
}  // namespace whirl
