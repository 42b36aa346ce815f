#include "analysis/attractor_census.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "analysis/census_core.hpp"
#include "analysis/shooting.hpp"
#include "analysis/sweep.hpp"
#include "duffing.hpp"
#include "integrate/stroboscope.hpp"

namespace whirl {
namespace {

using test::HardeningDuffing;
using Vector2 = Eigen::Vector2d;

constexpr double hd_delta = 0.1, hd_beta = 0.1, hd_gamma = 0.3;

// Independent of the library: fixed-step RK4 over 200 periods from y (transients decay by 0.76 a period), then
// the largest |x| over one period.
double brute_force_amplitude(double omega, Vector2 y) {
  const int steps = 200, periods = 200;
  const double h = 2.0 * std::numbers::pi / omega / steps;
  auto f = [&](double t, const Vector2& s) {
    return Vector2(s[1], -hd_delta * s[1] - s[0] - hd_beta * s[0] * s[0] * s[0] + hd_gamma * std::cos(omega * t));
  };
  double amplitude = 0.0;
  for (int k = 0; k < periods; ++k)
    for (int i = 0; i < steps; ++i) {
      const double t = (k * steps + i) * h;
      const Vector2 a = f(t, y), b = f(t + h / 2, y + h / 2 * a), c = f(t + h / 2, y + h / 2 * b),
                    d = f(t + h, y + h * c);
      y += h / 6 * (a + 2 * b + 2 * c + d);
      if (k == periods - 1) amplitude = std::max(amplitude, std::abs(y[0]));
    }
  return amplitude;
}

// The census core's policy for the hardening Duffing oscillator: settled when three section points agree to
// 1e-10, classified by Newton shooting of the period-1 map (the only periods it has between its folds).
struct DuffingPolicy {
  using System = HardeningDuffing;
  HardeningDuffing duffing;
  const System& system() const { return duffing; }
  double period() const { return 2.0 * std::numbers::pi / duffing.omega; }
  double section_time(long k) const { return 2.0 * std::numbers::pi * static_cast<double>(k) / duffing.omega; }
  SolverSettings solver() const { return {}; }
  int transient_cap() const { return 2000; }
  int history() const { return 3; }
  bool settled(const std::vector<Vector2>& recent, int&) const {
    return recent.size() == 3 && (recent[2] - recent[1]).cwiseAbs().maxCoeff() < 1e-10 &&
           (recent[1] - recent[0]).cwiseAbs().maxCoeff() < 1e-10;
  }
  CensusCandidate<2> classify(const Vector2& at_section) const {
    const auto orbit = shoot_orbit(duffing, 0.0, period(), at_section, 1, solver());
    CensusCandidate<2> c;
    c.response = {ResponseKind::periodic, 1};
    c.stable_periodic = orbit.stable();
    c.orbit = orbit.points;
    c.monodromy = orbit.monodromy;
    c.multipliers = orbit.multipliers;
    c.max_radius = brute_force_amplitude(duffing.omega, orbit.points.front());
    return c;
  }
};

// Starts over the box |x| ≤ 3, |x'| ≤ 3 from the Halton points in bases 2 and 3.
std::vector<BasicCensusStart<2>> box_starts(int count) {
  std::vector<BasicCensusStart<2>> starts;
  for (int i = 1; i <= count; ++i) {
    BasicCensusStart<2> s;
    s.state = Vector2(6.0 * radical_inverse(i, 2) - 3.0, 6.0 * radical_inverse(i, 3) - 3.0);
    s.sampled = true;
    s.origin = "halton-" + std::to_string(i);
    starts.push_back(s);
  }
  return starts;
}

// Between its folds the hardening Duffing oscillator has two stable period-1 orbits. The census finds
// exactly those two; every start's attractor (captured early or classified) is the one a plain RK4 run of
// 200 periods from it settles on; and the large orbit's basin fraction agrees with a dense 40 × 40 grid of
// such runs over the same box to within the census's Wilson 95% interval.
TEST(AttractorCensus, FindsBothCoexistingDuffingOrbitsWithTheirBasins) {
  const double omega = 1.18;
  const DuffingPolicy policy{{hd_delta, hd_beta, hd_gamma, omega}};
  const auto starts = box_starts(256);
  const BasicSpeedCensus<2> census = run_census<DuffingPolicy, 2>(policy, omega, starts, CensusSettings{}, 2);
  ASSERT_EQ(census.attractors.size(), 2u);
  EXPECT_EQ(census.sampled, 256);
  int large = -1;
  for (int a = 0; a < 2; ++a) {
    EXPECT_TRUE(census.attractors[a].response.synchronous());
    ASSERT_EQ(census.attractors[a].orbit.size(), 1u);
    if (census.attractors[a].max_radius > 1.5) large = a;
  }
  ASSERT_GE(large, 0);
  EXPECT_LT(census.attractors[1 - large].max_radius, 1.5);
  int captured = 0, disagreements = 0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    captured += census.results[i].captured;
    const bool big = brute_force_amplitude(omega, starts[i].state) > 1.5;
    disagreements += big != (census.results[i].attractor == large);
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(captured, 200) << "most starts end early in a known orbit's neighbourhood";

  int hits = 0;
  const int side = 40;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      hits += brute_force_amplitude(omega, Vector2(-3.0 + 6.0 * (i + 0.5) / side, -3.0 + 6.0 * (j + 0.5) / side)) > 1.5;
  const double reference = static_cast<double>(hits) / (side * side);
  const BasinInterval& basin = census.attractors[large].basin;
  EXPECT_GT(reference, basin.low);
  EXPECT_LT(reference, basin.high);
  EXPECT_GT(basin.fraction, 0.05);
  EXPECT_LT(basin.fraction, 0.95);
  EXPECT_NEAR(census.attractors[0].basin.fraction + census.attractors[1].basin.fraction, 1.0, 1e-15);
}

// Far below its folds (ω = 0.6) the oscillator has one attractor: every start reaches it, fraction 1.
TEST(AttractorCensus, FindsExactlyOneAttractorWhereThereIsOne) {
  const double omega = 0.6;
  const DuffingPolicy policy{{hd_delta, hd_beta, hd_gamma, omega}};
  const BasicSpeedCensus<2> census = run_census<DuffingPolicy, 2>(policy, omega, box_starts(64), CensusSettings{}, 1);
  ASSERT_EQ(census.attractors.size(), 1u);
  EXPECT_EQ(census.attractors[0].sampled_hits, 64);
  EXPECT_EQ(census.attractors[0].basin.fraction, 1.0);
  EXPECT_EQ(census.attractors[0].basin.high, 1.0);
  EXPECT_NEAR(census.attractors[0].basin.low, 0.9434, 1e-4);  // Wilson, 64 of 64
}

// The Wilson score interval against its closed form, worked by hand: p̂ = 1/2 of 64 gives 0.5 ± 0.118979;
// 0 of 64 gives [0, 0.056624]; and for large n it approaches the normal interval p̂ ± z√(p̂(1 − p̂)/n).
TEST(AttractorCensus, WilsonIntervalsMatchTheBinomialFormula) {
  const BasinInterval half = wilson_interval(32, 64);
  EXPECT_DOUBLE_EQ(half.fraction, 0.5);
  EXPECT_NEAR(half.low, 0.5 - 0.118979, 1e-6);
  EXPECT_NEAR(half.high, 0.5 + 0.118979, 1e-6);
  const BasinInterval none = wilson_interval(0, 64);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.056624, 1e-6);
  const int n = 1000000;
  const BasinInterval big = wilson_interval(300000, n);
  const double normal = 1.959963984540054 * std::sqrt(0.3 * 0.7 / n);
  EXPECT_NEAR(big.high - big.low, 2.0 * normal, 1e-8);
  EXPECT_NEAR(0.5 * (big.high + big.low), 0.3, 1e-6);
  const BasinInterval empty = wilson_interval(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
}

TEST(AttractorCensus, HaltonStartsFillTheirDiscsReproducibly) {
  EXPECT_DOUBLE_EQ(radical_inverse(1, 2), 0.5);
  EXPECT_DOUBLE_EQ(radical_inverse(6, 2), 0.375);      // 110₂ → 0.011₂
  EXPECT_DOUBLE_EQ(radical_inverse(5, 3), 7.0 / 9.0);  // 12₃ → 0.21₃
  CensusSettings settings;
  settings.starts = 512;
  settings.position_radius = 0.4;
  settings.velocity_bound = 0.3;
  const auto starts = sampled_starts(settings);
  ASSERT_EQ(starts.size(), 512u);
  int inner = 0;
  for (const CensusStart& s : starts) {
    EXPECT_LE(std::hypot(s.state[0], s.state[1]), 0.4 + 1e-15);
    EXPECT_LE(std::hypot(s.state[2], s.state[3]), 0.3 + 1e-15);
    EXPECT_TRUE(s.sampled);
    inner += std::hypot(s.state[0], s.state[1]) < 0.4 / std::sqrt(2.0);
  }
  EXPECT_NEAR(inner / 512.0, 0.5, 0.02);  // area-uniform: half the points in the inner half of the area
  EXPECT_EQ(sampled_starts(settings)[100].state, starts[100].state);
}

// The model's defaults are the paper study's rotor and PD gains (model/params.hpp): U = 0.2, Kc = 0.2, μ = 0.3,
// c = 0.5, α = 0.15, W = 0; p = 1.255, d = 0.045.
RotorParams paper_rotor() { return RotorParams{}; }
ControllerGains paper_pd() { return ControllerGains{}; }

SweepSettings census_sweep() {
  SweepSettings sweep;
  sweep.simulation.transient_periods = 1000;
  sweep.simulation.section_points = 128;
  return sweep;
}

// docs/numerics.md ("Attractor census"): a refined stable orbit is one already found when its points are closer
// than match_tol under some cyclic shift; exactly match_tol apart they are two attractors. The tolerance here is
// 2⁻²⁰ so that the distances below are exact in binary.
TEST(AttractorCensus, TwoRefinedOrbitsAreOneAttractorOnlyCloserThanMatchTol) {
  using V = Eigen::Vector2d;
  CensusSettings settings;
  settings.match_tol = std::ldexp(1.0, -20);
  BasicSpeedCensus<2> census;
  census.attractors.resize(1);
  census.attractors[0].response = ResponseClass{ResponseKind::periodic, 2};
  census.attractors[0].orbit = {V(0.5, 0.25), V(-0.5, 0.125)};
  const auto matched = [&](double dx) {
    CensusCandidate<2> c;
    c.response = ResponseClass{ResponseKind::periodic, 2};
    c.stable_periodic = true;
    c.orbit = {V(-0.5 + dx, 0.125), V(0.5, 0.25)};  // the same cycle from its other point
    return census_detail::match<2>(c, census, {}, settings);
  };
  const double tol = settings.match_tol, ulp = std::ldexp(1.0, -54);  // ulp: of a coordinate just under 0.5
  EXPECT_EQ(matched(0.0), 0);
  EXPECT_EQ(matched(tol / 2), 0);     // inside
  EXPECT_EQ(matched(tol - ulp), 0);   // just inside
  EXPECT_EQ(matched(tol), -1);        // exactly at it: two
  EXPECT_EQ(matched(tol + ulp), -1);  // just outside
  EXPECT_EQ(census_detail::cyclic_distance(census.attractors[0].orbit,
                                           std::vector<V>{V(-0.5 + settings.match_tol, 0.125), V(0.5, 0.25)}),
            settings.match_tol);
}

// A period-3 orbit (PD's rub band near Ω = 1.58) reached from two starts on different points of its cycle is
// one attractor, reached by all of them; a later start on the cycle is captured within the n periods it takes to
// come round to the orbit's point 0.
TEST(AttractorCensus, CountsAPeriodThreeOrbitOnceFromAnyOfItsPoints) {
  const RotorParams rotor = paper_rotor();
  const ControllerGains gains = paper_pd();
  const double Omega = 1.58;
  SweepSettings sweep = census_sweep();
  sweep.simulation.section_phase = 0.0;
  const SpeedResult from_rest = analyse_speed(rotor, gains, Omega, State::Zero(), sweep);
  ASSERT_EQ(from_rest.classification.response, (ResponseClass{ResponseKind::periodic, 3}))
      << from_rest.classification.evidence;
  const auto& points = from_rest.classification.orbit.points;
  // A first batch of eight starts on its three points (run together, matched afterwards), then one more start
  // on its point 0, which meets the attractor found in the first batch.
  std::vector<CensusStart> starts(9);
  for (int j = 0; j < 8; ++j) starts[j].state = points[(j + 1) % 3];
  starts[8].state = points[0];
  const SpeedCensus census = rotor_census(rotor, gains, Omega, starts, sweep, CensusSettings{}, 1);
  ASSERT_EQ(census.attractors.size(), 1u);
  EXPECT_EQ(census.attractors[0].response, (ResponseClass{ResponseKind::periodic, 3}));
  EXPECT_EQ(census.attractors[0].starts, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_TRUE(census.results[8].captured);
  EXPECT_LE(census.results[8].periods, 3);
}

// The census of one speed is bitwise the same on one thread and two, and so is a grid of speeds.
TEST(AttractorCensus, IsBitwiseTheSameForAnyThreadCount) {
  const RotorParams rotor = paper_rotor();
  const ControllerGains gains = paper_pd();
  CensusSettings settings;
  settings.starts = 24;
  const SweepSettings sweep = census_sweep();
  const std::vector<double> omegas{0.3, 1.9};
  const auto one = rotor_censuses(rotor, gains, omegas, {}, sweep, settings, 1);
  const auto two = rotor_censuses(rotor, gains, omegas, {}, sweep, settings, 2);
  const auto single = rotor_census(rotor, gains, 1.9, sampled_starts(settings), sweep, settings, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t s = 0; s < one.size(); ++s) {
    ASSERT_EQ(one[s].attractors.size(), two[s].attractors.size());
    for (std::size_t a = 0; a < one[s].attractors.size(); ++a) {
      EXPECT_EQ(one[s].attractors[a].starts, two[s].attractors[a].starts);
      EXPECT_EQ(one[s].attractors[a].response, two[s].attractors[a].response);
      EXPECT_EQ(one[s].attractors[a].max_radius, two[s].attractors[a].max_radius);
      EXPECT_EQ(one[s].attractors[a].orbit, two[s].attractors[a].orbit);
    }
    for (std::size_t i = 0; i < one[s].results.size(); ++i)
      EXPECT_EQ(one[s].results[i].periods, two[s].results[i].periods);
  }
  ASSERT_EQ(single.attractors.size(), one[1].attractors.size());
  for (std::size_t a = 0; a < single.attractors.size(); ++a)
    EXPECT_EQ(single.attractors[a].starts, one[1].attractors[a].starts);
}

// At Ω = 1.9 PD has a contact-free synchronous orbit (r ≈ 0.21) that the upward sweep sits on, while starts
// from rest strike the stator: the census lists both, and the envelope calls the speed safe if reached.
TEST(AttractorCensus, SeesTheSafeOrbitBesideTheStrikesAtPdOnePointNine) {
  const RotorParams rotor = paper_rotor();
  const ControllerGains gains = paper_pd();
  CensusSettings settings;
  settings.starts = 32;
  const SpeedCensus census = rotor_census(rotor, gains, 1.9, sampled_starts(settings), census_sweep(), settings, 2);
  int synchronous = -1, struck = -1;
  for (const CensusAttractor& a : census.attractors) {
    if (a.response.synchronous() && a.max_radius < 0.3) synchronous = a.id;
    if (a.response.kind == ResponseKind::struck_stator) struck = a.id;
  }
  ASSERT_GE(synchronous, 0);
  EXPECT_NEAR(census.attractors[synchronous].max_radius, 0.21, 0.02);
  EXPECT_EQ(census.attractors[synchronous].contact_fraction, 0.0);
  EXPECT_GT(census.attractors[synchronous].sampled_hits, 0);
  const EnvelopeVerdict verdict = envelope_verdict(census, SafetyLimits{});
  EXPECT_NE(verdict, EnvelopeVerdict::no_safe_attractor);
  if (struck >= 0) {
    EXPECT_EQ(verdict, EnvelopeVerdict::safe_if_reached);
  }
}

// The verdicts from their definition: all starts safe; a safe attractor beside strikes; only strikes; and an
// orbit beyond the radius limit is not safe.
TEST(AttractorCensus, EnvelopeVerdictsFollowTheirDefinition) {
  SpeedCensus census;
  census.sampled = 4;
  CensusAttractor orbit;
  orbit.response = {ResponseKind::periodic, 1};
  orbit.max_radius = 0.3;
  orbit.starts = {0, 1, 2, 3};
  orbit.sampled_hits = 4;
  census.attractors = {orbit};
  EXPECT_EQ(envelope_verdict(census, {}), EnvelopeVerdict::safe);
  EXPECT_EQ(unsafe_fraction(census, {}).fraction, 0.0);
  CensusAttractor strike;
  strike.response = {ResponseKind::struck_stator, 0};
  strike.starts = {3};
  strike.sampled_hits = 1;
  census.attractors[0].starts = {0, 1, 2};
  census.attractors[0].sampled_hits = 3;
  census.attractors.push_back(strike);
  EXPECT_EQ(envelope_verdict(census, {}), EnvelopeVerdict::safe_if_reached);
  EXPECT_EQ(unsafe_fraction(census, {}).fraction, 0.25);
  SafetyLimits tight;
  tight.radius_limit = 0.3;  // inclusive: an orbit exactly at the limit is still safe
  EXPECT_EQ(envelope_verdict(census, tight), EnvelopeVerdict::safe_if_reached);
  tight.radius_limit = std::nextafter(0.3, 0.0);
  EXPECT_EQ(envelope_verdict(census, tight), EnvelopeVerdict::no_safe_attractor);
  census.attractors.erase(census.attractors.begin());
  EXPECT_EQ(envelope_verdict(census, {}), EnvelopeVerdict::no_safe_attractor);
  EXPECT_EQ(to_string(EnvelopeVerdict::safe_if_reached), "safe-if-reached");
}

// Both limits of a safe attractor on both sides (docs/numerics.md, census): largest radius at most
// radius_limit and contact fraction at most contact_limit, each inclusive; an absorbing one is never safe.
TEST(AttractorCensus, SafetyLimitsAreInclusiveOnBothSides) {
  CensusAttractor rub;
  rub.response = {ResponseKind::periodic, 1};
  rub.max_radius = 0.6;
  rub.contact_fraction = 0.25;
  const SafetyLimits defaults;
  EXPECT_EQ(defaults.radius_limit, 0.98);
  EXPECT_EQ(defaults.contact_limit, 1.0);
  EXPECT_TRUE(safe_attractor(rub, defaults));  // rub allowed by default
  SafetyLimits limits;
  limits.contact_limit = 0.25;
  EXPECT_TRUE(safe_attractor(rub, limits));  // at the limit: safe
  limits.contact_limit = std::nextafter(0.25, 0.0);
  EXPECT_FALSE(safe_attractor(rub, limits));
  limits = SafetyLimits{};
  rub.max_radius = 0.98;
  EXPECT_TRUE(safe_attractor(rub, limits));
  rub.max_radius = std::nextafter(0.98, 1.0);
  EXPECT_FALSE(safe_attractor(rub, limits));
  rub.max_radius = 0.5;
  rub.response = {ResponseKind::struck_stator, 0};
  EXPECT_FALSE(safe_attractor(rub, limits));
}

}  // namespace
}  // namespace whirl
