#include "analysis/runup.hpp"

#include "model/ramp_system.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace whirl {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// A rotor far inside its clearance with no coupling: x'' + d x' + (p − 1) x = U (Ω² cos φ + Ω̇ sin φ) to
// O(x²) (docs/model.md), y alike with sin and −cos; the magnets' cubic terms are 1e-4 of the linear ones here.
RotorParams linear_rotor() {
  RotorParams r;
  r.U = 2e-3;
  r.alpha = 0.0;
  r.Kc = 0.2;
  r.clearance = 0.9;
  r.W = 0.0;
  return r;
}

ControllerGains pd(double p = 1.255, double d = 0.045) {
  ControllerGains g;
  g.kind = ControllerKind::pd;
  g.p = p;
  g.d = d;
  return g;
}

RunupSettings settings() {
  RunupSettings s;
  s.sweep.simulation.transient_periods = 3000;
  s.sweep.simulation.section_points = 16;
  s.sweep.simulation.samples_per_period = 0;
  s.samples_per_period = 32;
  return s;
}

// The same passage integrated independently: the linear equations above by classical RK4 at a fixed step,
// from the same state. Returns the largest radius and the Ω at which it occurred.
struct Peak {
  double radius = 0.0, Omega = 0.0;
};
Peak linear_passage(double k, double d, double U, double from, double to, double rate, const State& start,
                    double phase0) {
  const double duration = (to - from) / rate, h = 0.02;
  const auto f = [&](double tau, const State& s) {
    const double Omega = from + rate * tau, phi = phase0 + from * tau + 0.5 * rate * tau * tau;
    State ds;
    ds << s[2], s[3], -k * s[0] - d * s[2] + U * (Omega * Omega * std::cos(phi) + rate * std::sin(phi)),
        -k * s[1] - d * s[3] + U * (Omega * Omega * std::sin(phi) - rate * std::cos(phi));
    return ds;
  };
  State s = start;
  Peak peak;
  const long steps = static_cast<long>(std::ceil(duration / h));
  for (long i = 0; i < steps; ++i) {
    const double tau = i * h, hh = std::min(h, duration - tau);
    const State k1 = f(tau, s), k2 = f(tau + hh / 2, s + hh / 2 * k1), k3 = f(tau + hh / 2, s + hh / 2 * k2),
                k4 = f(tau + hh, s + hh * k3);
    s += hh / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double r = std::hypot(s[0], s[1]);
    if (r > peak.radius) peak = {r, from + rate * (tau + hh)};
  }
  return peak;
}

// Steady amplitude of the linear rotor at Ω: U Ω² / √((k − Ω²)² + (dΩ)²) (a circle: r is constant).
double steady_amplitude(double k, double d, double U, double Omega) {
  return U * Omega * Omega / std::hypot(k - Omega * Omega, d * Omega);
}

// Largest steady amplitude over Ω (fine grid).
double steady_peak(double k, double d, double U) {
  double best = 0.0;
  for (double Omega = 0.3; Omega <= 0.8; Omega += 1e-5) best = std::max(best, steady_amplitude(k, d, U, Omega));
  return best;
}

TEST(Runup, LinearPassageMatchesAnIndependentIntegrationAtEveryRate) {
  const RotorParams rotor = linear_rotor();
  const ControllerGains gains = pd();
  const double k = gains.p - 1.0, from = 0.3, to = 0.75;
  const RunupSettings s = settings();
  const SpeedResult settled = settle_at(rotor, gains, from, s.sweep);
  ASSERT_EQ(settled.classification.response.label(), "period-1");
  double previous_delay = 0.0;
  for (double rate : {1e-3, 3e-4, 1e-4}) {
    const RampOutcome o = run_ramp(rotor, gains, from, to, rate, settled.final_state, 0.0, s);
    ASSERT_EQ(o.verdict, "passes") << rate;
    const Peak reference = linear_passage(k, gains.d, rotor.U, from, to, rate, settled.final_state, 0.0);
    // Tolerance: the magnets' cubic terms (x² ~ 1e-4 relative at these amplitudes) and RK4's h⁴ error.
    EXPECT_NEAR(o.max_radius / reference.radius, 1.0, 2e-3) << rate;
    EXPECT_NEAR(o.max_radius_Omega, reference.Omega, 2e-3) << rate;
    // The peak comes after the natural frequency √k on a run-up, later the faster the ramp.
    const double delay = o.max_radius_Omega - std::sqrt(k);
    EXPECT_GT(delay, 0.0) << rate;
    if (previous_delay > 0.0) {
      EXPECT_LT(delay, previous_delay) << rate;
    }
    previous_delay = delay;
  }
}

// As the rate goes to zero the ramp's envelope approaches the steady amplitude curve, at the peak and away
// from it; a fast passage peaks well below the steady peak (it has no time to build up). Measured (U = 2e-3):
// the peak 13.6% below at 1e-3, then within 0.2% (1e-4) and 0.12% (1e-5) — a slow ramp overshoots the
// steady peak by about a tenth of a percent, the same at U = 5e-4 (so not the magnets' nonlinearity).
TEST(Runup, SlowRampsApproachTheSteadyAmplitude) {
  const RotorParams rotor = linear_rotor();
  const ControllerGains gains = pd();
  const double k = gains.p - 1.0, from = 0.3, to = 0.75;
  const RunupSettings s = settings();
  const SpeedResult settled = settle_at(rotor, gains, from, s.sweep);
  const double peak = steady_peak(k, gains.d, rotor.U);
  double previous_gap = 1.0;
  for (double rate : {1e-3, 1e-4, 1e-5}) {
    const RampOutcome o = run_ramp(rotor, gains, from, to, rate, settled.final_state, 0.0, s);
    const double gap = std::abs(1.0 - o.max_radius / peak);
    EXPECT_LT(gap, previous_gap) << rate;
    previous_gap = gap;
    if (rate == 1e-3) {
      EXPECT_GT(1.0 - o.max_radius / peak, 0.1);
    }
    if (rate == 1e-5) {
      EXPECT_LT(gap, 3e-3);
      // Off resonance the envelope is the steady amplitude (period by period) to 1%.
      for (std::size_t p = 0; p < o.envelope_Omega.size(); ++p) {
        const double Omega = o.envelope_Omega[p];
        if (Omega > 0.35 && Omega < 0.45) {
          EXPECT_NEAR(o.envelope_radius[p] / steady_amplitude(k, gains.d, rotor.U, Omega), 1.0, 0.01) << Omega;
        }
      }
    }
  }
}

TEST(Runup, CoastDownPeaksBelowTheNaturalFrequency) {
  const RotorParams rotor = linear_rotor();
  const ControllerGains gains = pd();
  const RunupSettings s = settings();
  const std::vector<RampOutcome> out = run_runup(rotor, gains, 0.75, 0.3, {3e-4}, s);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].verdict, "passes");
  EXPECT_LT(out[0].max_radius_Omega, std::sqrt(gains.p - 1.0));
  EXPECT_NEAR(out[0].duration, 0.45 / 3e-4, 1e-9);
  EXPECT_NEAR(out[0].end_tau, out[0].duration, 1e-9);
}

TEST(Runup, HistoryIsDecimatedAtTheStatedRowsPerForcingPeriod) {
  const RotorParams rotor = linear_rotor();
  const ControllerGains gains = pd();
  RunupSettings s = settings();
  s.samples_per_period = 8;
  const SpeedResult settled = settle_at(rotor, gains, 0.3, s.sweep);
  const RampOutcome o = run_ramp(rotor, gains, 0.3, 0.4, 1e-3, settled.final_state, 0.0, s);
  const double periods = ramp_periods(0.3, 0.4, 1e-3);  // (0.16 − 0.09) / 2e-3 / 2π = 5.57
  EXPECT_EQ(static_cast<long>(o.history.size()), static_cast<long>(std::floor(periods * 8)) + 1);
  // Consecutive rows are an eighth of a turn of the forcing phase apart.
  for (std::size_t i = 1; i < o.history.size(); ++i) {
    const double t0 = o.history[i - 1].tau, t1 = o.history[i].tau;
    const double advance = 0.3 * (t1 - t0) + 0.5e-3 * (t1 * t1 - t0 * t0);
    EXPECT_NEAR(advance, two_pi / 8, 1e-9);
  }
  EXPECT_NEAR(o.history.back().Omega, 0.3 + 1e-3 * o.history.back().tau, 1e-12);
}

// The paper's PD rotor run up through its strike band: a fast ramp passes on inertia where a slow one
// follows the branch into the auxiliary bearing (docs/numerics.md measures the rates).
TEST(Runup, ContactIsReportedWithItsSpeedAndForce) {
  RotorParams rotor;  // the paper's: U = 0.2, Kc = 0.2, μ = 0.3, c = 0.5, α = 0.15
  const ControllerGains gains = pd();
  RunupSettings s = settings();
  s.branch_speeds = 6;
  const std::vector<RampOutcome> out = run_runup(rotor, gains, 0.2, 0.6, {2e-4}, s);
  ASSERT_EQ(out.size(), 1u);
  const RampOutcome& o = out[0];
  EXPECT_GT(o.contacts, 0);
  EXPECT_GT(o.contact_time, 0.0);
  EXPECT_GT(o.first_contact_Omega, 0.2);
  // The force is the penalty law at the largest penetration reached in contact.
  EXPECT_LE(o.max_contact_force, rotor.Kc * (o.max_radius - rotor.clearance) + 1e-12);
  EXPECT_GT(o.max_contact_force, 0.0);
  EXPECT_FALSE(o.branch.empty());
  EXPECT_DOUBLE_EQ(o.branch.front().Omega, 0.2);
  EXPECT_TRUE(o.branch.front().on_branch);  // it starts on the attractor it was settled on
}

TEST(Runup, RampPeriodsCountTheForcingPhase) {
  EXPECT_NEAR(ramp_periods(0.1, 2.0, 1e-4), (4.0 - 0.01) / 2e-4 / two_pi, 1e-9);
  EXPECT_NEAR(ramp_periods(2.0, 0.1, 1e-4), ramp_periods(0.1, 2.0, 1e-4), 1e-9);
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

// A forward circle of radius 0.1 at the forcing phase of a ramp 0.4 → 0.6 at 1e-3, sampled as a ramp's history:
// 64 forcing periods of `per` rows each.
RampOutcome forward_circle_ramp(int per) {
  RampOutcome o;
  o.from = 0.4;
  o.to = 0.6;
  o.rate = 1e-3;
  const SpeedRamp ramp{0.0, 0.0, 0.4, 1e-3};
  for (long j = 0; j < 64L * per; ++j) {
    const double tau = ramp.tau_at_advance(two_pi * static_cast<double>(j) / per);
    const double phi = ramp.phase_at(tau);
    o.history.push_back({tau, ramp.Omega_at(tau), State(0.1 * std::cos(phi), 0.1 * std::sin(phi), 0, 0), 0.0});
  }
  return o;
}

// On the forward circle every short-time spectrum's strongest line is +Ω at its window's middle speed, with r² = 0.01
// of power (−20 dB), and the backward side holds nothing comparable.
TEST(RampSpectrogram, AForwardCircleIsALineAtPlusOmega) {
  const int per = 16;
  const RampOutcome o = forward_circle_ramp(per);
  const std::vector<ShortTimeSpectrum> columns = ramp_spectrogram(o, per, 16);
  ASSERT_EQ(columns.size(), 4u);
  for (const ShortTimeSpectrum& c : columns) {
    std::size_t best = 0;
    double backward = -1e300;
    for (std::size_t k = 0; k < c.power_db.size(); ++k) {
      if (c.power_db[k] > c.power_db[best]) best = k;
      if (c.frequency[k] < 0) backward = std::max(backward, c.power_db[k]);
    }
    EXPECT_NEAR(c.frequency[best], c.omega_mid, 1e-12);
    EXPECT_NEAR(c.power_db[best], -20.0, 0.1);
    EXPECT_LT(backward, c.power_db[best] - 60.0);
    EXPECT_LT(c.omega_from, c.omega_mid);
    EXPECT_LT(c.omega_mid, c.omega_to);
  }
}

// N = Ω/√(2πR): at R = 1e-3 and Ω = 1 the resolution Ω/N and the speed change 2πRN/Ω across the window are both
// 0.079; clamped to [4, 32].
TEST(RampSpectrogram, WindowsBalanceResolutionAgainstTheSpeedChange) {
  const SpectrogramSettings s;
  EXPECT_EQ(spectrogram_window_periods(1.0, 1e-3, s), 13);  // 12.6
  EXPECT_EQ(spectrogram_window_periods(0.1, 1e-3, s), 4);   // 1.3: the lower clamp
  EXPECT_EQ(spectrogram_window_periods(2.0, 1e-5, s), 32);  // 252: the upper clamp
}

// Overlapping windows on the same forward circle: each window of N periods starts N/4 periods after the one
// before, and every column still reads +Ω at −20 dB.
TEST(RampSpectrogram, OverlappingWindowsStartEveryQuarterWindow) {
  const int per = 16;
  const RampOutcome o = forward_circle_ramp(per);
  const std::vector<ShortTimeSpectrum> columns = ramp_spectrogram(o, per, SpectrogramSettings{});
  ASSERT_GE(columns.size(), 10u);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const ShortTimeSpectrum& c = columns[i];
    EXPECT_EQ(c.periods, spectrogram_window_periods(c.omega_from, 1e-3, SpectrogramSettings{}));
    std::size_t best = 0;
    for (std::size_t k = 0; k < c.power_db.size(); ++k)
      if (c.power_db[k] > c.power_db[best]) best = k;
    EXPECT_NEAR(c.frequency[best], c.omega_mid, 1e-12);
    EXPECT_NEAR(c.power_db[best], -20.0, 0.1);
    if (i > 0) {
      EXPECT_LT(columns[i - 1].omega_mid, c.omega_mid);
      EXPECT_LT(c.omega_from, columns[i - 1].omega_to);  // they overlap
    }
  }
}

}  // namespace
}  // namespace whirl

namespace whirl {
namespace {

// The branch comparison (docs/numerics.md, "Run-up, coast-down and drop"): at each chain speed the ramp reached,
// the ramp's largest radius over the n forcing periods from the one in which it passes that speed (n the steady
// period) against the steady largest radius; off the branch where they differ by more than 25% of the steady
// radius and by more than 0.02, unless the ramp's radius agrees with a steady state at a chain speed those
// periods cover (both ends included); `left_branch_Omega` the first speed off it in the ramp's order.

// A ramp as the comparison reads it: Ω at the start of each forcing period, the largest radius in it, and where
// it ended (`end`, the ramp's `to` unless it struck first).
RampOutcome ramp_of(double from, double to, double end, std::vector<double> starts, std::vector<double> radii) {
  RampOutcome o;
  o.from = from;
  o.to = to;
  o.rate = 1e-3;
  o.end_tau = std::abs(end - from) / o.rate;
  o.envelope_Omega = std::move(starts);
  o.envelope_radius = std::move(radii);
  return o;
}

SpeedResult steady(double Omega, double radius, const std::string& cls = "period-1") {
  SpeedResult s;
  s.Omega = Omega;
  s.classification.response = parse_response_class(cls);
  s.max_radius = radius;
  return s;
}

ChainResult chain_of(std::vector<SpeedResult> speeds) {  // ascending Ω, as run_sweeps returns it
  ChainResult c;
  c.speeds = std::move(speeds);
  return c;
}

// Up 0.5 → 0.6 in five forcing periods starting at 0.50, 0.52, …, 0.58; `r1` the largest radius of the second.
RampOutcome five_periods(double r1) {
  return ramp_of(0.5, 0.6, 0.6, {0.50, 0.52, 0.54, 0.56, 0.58}, {0.1, r1, 0.1, 0.1, 0.1});
}

// The ramp's radius in the second period against one steady radius at Ω = 0.53, which it passes there.
bool on_branch_at(double ramp_radius, double steady_radius) {
  RampOutcome o = five_periods(ramp_radius);
  compare_ramp_with_branch(o, chain_of({steady(0.53, steady_radius)}), 0.25);
  EXPECT_EQ(o.branch.size(), 1u);
  EXPECT_EQ(o.branch.at(0).ramp_radius, ramp_radius);
  EXPECT_EQ(o.left_branch_Omega.has_value(), !o.branch.at(0).on_branch);
  return o.branch.at(0).on_branch;
}

// The smallest ramp radius above `steady` whose difference from it is `limit` exactly in binary.
double at_difference(double steady_radius, double limit) {
  double r = steady_radius + limit;
  while (r - steady_radius > limit) r = std::nextafter(r, 0.0);
  while (r - steady_radius < limit) r = std::nextafter(r, 1.0);
  return r;
}

TEST(RampBranch, OffTheBranchBeyondAQuarterOfTheSteadyRadiusInclusive) {
  EXPECT_TRUE(on_branch_at(0.6, 0.5));                          // 20%: inside
  EXPECT_TRUE(on_branch_at(0.625, 0.5));                        // 25% exactly (0.125 in binary): on it
  EXPECT_FALSE(on_branch_at(std::nextafter(0.625, 1.0), 0.5));  // the least more: off
  EXPECT_TRUE(on_branch_at(0.375, 0.5));                        // 25% below: on it
  EXPECT_FALSE(on_branch_at(std::nextafter(0.375, 0.0), 0.5));  // the least more below: off
  EXPECT_FALSE(on_branch_at(0.8, 0.5));
}

TEST(RampBranch, ASmallOrbitIsOffOnlyBeyondTheFloorInclusive) {
  EXPECT_EQ(ramp_branch_floor, 0.02);
  const double s = 0.0078125;  // 2⁻⁷: 25% of it is 0.002, the floor decides; s + 0.02 − s is 0.02 in binary
  const double at = at_difference(s, ramp_branch_floor);
  EXPECT_TRUE(on_branch_at(s + 0.015, s));  // 190%, but under the floor: inside
  EXPECT_TRUE(on_branch_at(at, s));         // exactly the floor: on it
  EXPECT_FALSE(on_branch_at(std::nextafter(at, 1.0), s));
}

TEST(RampBranch, APeriodNSteadyStateIsComparedOverNPeriodsFromThePassage) {
  RampOutcome o = ramp_of(0.5, 0.6, 0.6, {0.50, 0.52, 0.54, 0.56, 0.58}, {0.1, 0.2, 0.7, 0.1, 0.1});
  compare_ramp_with_branch(o, chain_of({steady(0.53, 0.7, "period-2")}), 0.25);
  ASSERT_EQ(o.branch.size(), 1u);
  EXPECT_EQ(o.branch[0].ramp_radius, 0.7);  // periods 2 and 3, from 0.52 to 0.56
  EXPECT_TRUE(o.branch[0].on_branch);
  // One forcing period only: the ramp's radius is that period's.
  RampOutcome one = ramp_of(0.5, 0.6, 0.51, {0.50}, {0.3});
  compare_ramp_with_branch(one, chain_of({steady(0.505, 0.3), steady(0.55, 0.3)}), 0.25);
  ASSERT_EQ(one.branch.size(), 1u);  // 0.55 was not reached
  EXPECT_EQ(one.branch[0].ramp_radius, 0.3);
  EXPECT_TRUE(one.branch[0].on_branch);
  // A ramp that struck before a whole period has no radius to compare: off wherever its steady orbit is not tiny.
  RampOutcome none = ramp_of(0.5, 0.6, 0.5, {}, {});
  compare_ramp_with_branch(none, chain_of({steady(0.5, 0.3)}), 0.25);
  ASSERT_EQ(none.branch.size(), 1u);
  EXPECT_EQ(none.branch[0].ramp_radius, 0.0);
  EXPECT_FALSE(none.branch[0].on_branch);
  EXPECT_EQ(none.left_branch_Omega, 0.5);
}

// A steep branch: the steady radius at 0.53 disagrees with the ramp's 0.5 in its period [0.52, 0.54], the one at
// a chain speed on either end of that period agrees, so it is on the branch; a chain speed past the period's
// end does not count.
TEST(RampBranch, ASteadyStateAtEitherEndOfThePeriodCounts) {
  const auto on_branch_at_053 = [](std::vector<SpeedResult> speeds) {
    RampOutcome o = ramp_of(0.5, 0.6, 0.6, {0.50, 0.52, 0.54, 0.56, 0.58}, {0.5, 0.5, 0.5, 0.5, 0.5});
    compare_ramp_with_branch(o, chain_of(std::move(speeds)), 0.25);
    for (const RampBranchPoint& p : o.branch)
      if (p.Omega == 0.53) return p.on_branch;
    ADD_FAILURE() << "no point at 0.53";
    return false;
  };
  EXPECT_FALSE(on_branch_at_053({steady(0.53, 0.3)}));
  EXPECT_TRUE(on_branch_at_053({steady(0.52, 0.5), steady(0.53, 0.3)}));  // the period's start
  EXPECT_TRUE(on_branch_at_053({steady(0.53, 0.3), steady(0.54, 0.5)}));  // its end, the next period's start
  EXPECT_FALSE(on_branch_at_053({steady(0.53, 0.3), steady(0.5401, 0.5)}));
  EXPECT_FALSE(on_branch_at_053({steady(0.5199, 0.5), steady(0.53, 0.3)}));
}

// The last period of a ramp that struck ends where it struck, Ω(τ_end) = from ± R τ_end: a chain speed a hair
// past that is not covered, in either direction.
TEST(RampBranch, TheLastPeriodEndsWhereTheRampEnded) {
  RampOutcome up = ramp_of(0.5, 0.6, 0.59, {0.50, 0.52, 0.54, 0.56, 0.58}, {0.5, 0.5, 0.5, 0.5, 0.5});
  const double up_end = up.from + up.rate * up.end_tau;
  compare_ramp_with_branch(up, chain_of({steady(0.55, 0.5), steady(0.585, 0.3), steady(up_end + 5e-5, 0.5)}), 0.25);
  ASSERT_EQ(up.branch.size(), 2u);
  EXPECT_TRUE(up.branch[0].on_branch);
  EXPECT_FALSE(up.branch[1].on_branch);  // 0.5 in [0.58, 0.59] against 0.3, and no agreeing chain speed in it
  EXPECT_EQ(up.left_branch_Omega, 0.585);
  compare_ramp_with_branch(up, chain_of({steady(0.55, 0.5), steady(0.585, 0.3), steady(up_end - 5e-5, 0.5)}), 0.25);
  ASSERT_EQ(up.branch.size(), 3u);
  EXPECT_TRUE(up.branch[1].on_branch);
  // A coast-down 0.6 → 0.5 that struck at 0.51, compared with an ascending chain: points in the ramp's order.
  RampOutcome down = ramp_of(0.6, 0.5, 0.51, {0.60, 0.58, 0.56, 0.54, 0.52}, {0.5, 0.3, 0.5, 0.3, 0.5});
  const double down_end = down.from - down.rate * down.end_tau;
  compare_ramp_with_branch(down,
                           chain_of({steady(down_end - 5e-5, 0.5), steady(0.515, 0.3), steady(0.55, 0.5),
                                     steady(0.57, 0.5), steady(0.59, 0.5)}),
                           0.25);
  ASSERT_EQ(down.branch.size(), 4u);
  EXPECT_EQ(down.branch[0].Omega, 0.59);
  EXPECT_EQ(down.branch[1].Omega, 0.57);
  EXPECT_FALSE(down.branch[1].on_branch);  // 0.3 in [0.58, 0.56] against 0.5
  EXPECT_EQ(down.branch[3].Omega, 0.515);
  EXPECT_FALSE(down.branch[3].on_branch);
  EXPECT_EQ(down.left_branch_Omega, 0.57);  // the first in the ramp's order, not the lowest
}

// A steady state that strikes the stator at its speed is where the ramp, which does not, has left it.
TEST(RampBranch, AStruckSteadyStateIsOffTheBranch) {
  RampOutcome o = five_periods(0.5);
  compare_ramp_with_branch(o, chain_of({steady(0.53, 0.5, "struck-stator"), steady(0.55, 0.1)}), 0.25);
  ASSERT_EQ(o.branch.size(), 2u);
  EXPECT_FALSE(o.branch[0].on_branch);
  EXPECT_TRUE(o.branch[1].on_branch);
  EXPECT_EQ(o.left_branch_Omega, 0.53);
}

// Nothing is ramped from a settled state that strikes: the outcome keeps the start's class and radius.
TEST(Runup, AStruckStartIsNotRampedAndKeepsItsClass) {
  SpeedResult settled = steady(0.6, 0.55, "struck-stator");
  settled.stats.steps = 17;
  const RampOutcome o = ramp_from_settled(RotorParams{}, pd(), 0.6, 0.8, 1e-3, settled, settings());
  EXPECT_EQ(o.verdict, "struck-at-start");
  EXPECT_EQ(o.outcome, Outcome::struck_stator);
  EXPECT_EQ(o.start_class, parse_response_class("struck-stator"));
  EXPECT_EQ(o.start_radius, 0.55);
  EXPECT_NEAR(o.duration, 200.0, 1e-9);
  EXPECT_EQ(o.stats.steps, 17);
  EXPECT_TRUE(o.envelope_radius.empty());
}

// Each envelope entry starts a forcing period: φ(τ_k) − φ0 = 2πk with φ = Ω_a τ + Rτ²/2, so Ω_k = √(Ω_a² + 4πRk).
// A contact-free ramp has no strike and no contact force, and neither a speed for them.
TEST(Runup, EnvelopePeriodsStartAtWholeTurnsAndAPassHasNoStrike) {
  const RotorParams rotor = linear_rotor();
  const ControllerGains gains = pd();
  RunupSettings s = settings();
  s.samples_per_period = 8;
  const SpeedResult settled = settle_at(rotor, gains, 0.3, s.sweep);
  const RampOutcome o = run_ramp(rotor, gains, 0.3, 0.4, 1e-3, settled.final_state, 0.0, s);
  EXPECT_EQ(o.verdict, "passes");
  ASSERT_GE(o.envelope_Omega.size(), 5u);  // 5.57 periods
  ASSERT_EQ(o.envelope_Omega.size(), o.envelope_radius.size());
  for (std::size_t k = 0; k < o.envelope_Omega.size(); ++k)
    EXPECT_NEAR(o.envelope_Omega[k], std::sqrt(0.09 + 4.0 * std::numbers::pi * 1e-3 * static_cast<double>(k)), 1e-12)
        << k;
  EXPECT_TRUE(std::isnan(o.strike_tau));
  EXPECT_TRUE(std::isnan(o.strike_Omega));
  EXPECT_EQ(o.max_contact_force, 0.0);
  EXPECT_TRUE(std::isnan(o.max_contact_force_Omega));
}

// The quick study's PD rotor run up 0.4 → 0.8 at 10⁻²: it strikes the stator (at Ω* = 0.6655, τ = 26.55, as
// `whirl runup reports/quick.toml --controller pd --omega 0.4:0.8 --rate 1e-2`), after touching the auxiliary
// bearing at 0.438; the strike and the largest force are stated at the speeds where they happened.
TEST(Runup, AStrikeIsStatedAtTheSpeedWhereTheRampEnded) {
  const RotorParams rotor;  // the paper's, as reports/quick.toml
  const RunupSettings s = settings();
  const SpeedResult settled = settle_at(rotor, pd(), 0.4, s.sweep);
  const RampOutcome o = run_ramp(rotor, pd(), 0.4, 0.8, 1e-2, settled.final_state, 0.0, s);
  ASSERT_EQ(o.verdict, "strikes-stator");
  EXPECT_LT(o.end_tau, o.duration);
  EXPECT_EQ(o.strike_tau, o.end_tau);
  EXPECT_NEAR(o.strike_Omega, 0.4 + 1e-2 * o.end_tau, 1e-12);
  EXPECT_GT(o.max_contact_force, 0.0);
  EXPECT_GE(o.max_contact_force_Omega, o.first_contact_Omega);
  EXPECT_LE(o.max_contact_force_Omega, o.strike_Omega);
}

// Branch speeds: N ≥ 2 evenly spaced from FROM to TO compare the ramp with one steady chain; 0 (and 1, which
// spaces nothing) compare nothing.
TEST(Runup, TwoBranchSpeedsAreTheRampsEndsAndFewerCompareNothing) {
  const RotorParams rotor = linear_rotor();
  RunupSettings s = settings();
  s.keep_history = false;
  for (const int n : {0, 1, 2}) {
    s.branch_speeds = n;
    const std::vector<RampOutcome> out = run_runup(rotor, pd(), 0.3, 0.35, {1e-3}, s);
    ASSERT_EQ(out.size(), 1u);
    if (n < 2) {
      EXPECT_TRUE(out[0].branch.empty()) << n;
      continue;
    }
    ASSERT_GE(out[0].branch.size(), 1u);
    EXPECT_EQ(out[0].branch.front().Omega, 0.3);
    EXPECT_TRUE(out[0].branch.front().on_branch);
    EXPECT_LE(out[0].branch.size(), 2u);
  }
}

// A window is taken only when the history holds all its rows: a history that ends one row short of the last
// window's end loses that window, and one ending exactly at it keeps it.
TEST(RampSpectrogram, AWindowThatTheHistoryEndsInsideIsNotTaken) {
  const int per = 16;
  RampOutcome o = forward_circle_ramp(per);
  const std::vector<ShortTimeSpectrum> all = ramp_spectrogram(o, per, SpectrogramSettings{});
  ASSERT_GE(all.size(), 2u);
  std::size_t last = 0;  // the last window's last row
  while (last < o.history.size() && o.history[last].Omega != all.back().omega_to) ++last;
  ASSERT_LT(last, o.history.size());
  o.history.resize(last + 1);
  EXPECT_EQ(ramp_spectrogram(o, per, SpectrogramSettings{}).size(), all.size());  // ends exactly at it
  o.history.resize(last);
  const std::vector<ShortTimeSpectrum> fewer = ramp_spectrogram(o, per, SpectrogramSettings{});
  EXPECT_EQ(fewer.size(), all.size() - 1);  // ends one row inside it
  for (const ShortTimeSpectrum& c : fewer) EXPECT_LE(c.omega_to, o.history.back().Omega);
}

}  // namespace
}  // namespace whirl
