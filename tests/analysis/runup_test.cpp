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
