// Bearing loads along known orbits: the linear control law's current, the contact and friction of a circular
// whirl in the auxiliary bearing, and the saturation margin against the integrator's clip events.
#include "analysis/bearing_loads.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/sweep.hpp"

namespace whirl {
namespace {

// A circular forward whirl of radius A at rate w, N samples per period over `periods` periods.
void circle(double A, double w, int N, int periods, std::vector<double>& tau, std::vector<State>& s) {
  const double T = 2.0 * std::numbers::pi / w;
  for (int k = 0; k < N * periods; ++k) {
    const double t = T * k / N;
    tau.push_back(t);
    s.push_back(State(A * std::cos(w * t), A * std::sin(w * t), -A * w * std::sin(w * t), A * w * std::cos(w * t)));
  }
}

TEST(BearingLoads, CurrentDemandOfALinearOrbitIsTheControlLaw) {
  RotorParams rotor;
  const ControllerGains pd{ControllerKind::pd, 1.255, 0.0, 0.0, 0.045};
  const double A = 0.2, w = 0.37;
  const int N = 256;
  std::vector<double> tau;
  std::vector<State> s;
  circle(A, w, N, 3, tau, s);
  const BearingLoads l = bearing_loads(rotor, pd, w, tau, s);
  // i_x = −(p x + d x') = −A √(p² + d²w²) cos(wτ + φ): the peak is that amplitude (sampled: ≥ it × cos(π/N)), the
  // RMS over whole periods of uniform samples exactly that over √2.
  const double amp = A * std::sqrt(pd.p * pd.p + pd.d * pd.d * w * w);
  for (int a = 0; a < 2; ++a) {
    EXPECT_LE(l.axis_peak[a], amp * (1 + 1e-15));
    EXPECT_GE(l.axis_peak[a], amp * std::cos(std::numbers::pi / N));
    EXPECT_NEAR(l.axis_rms[a], amp / std::sqrt(2.0), 1e-13);
  }
  // Coils carry 1 ∓ i: RMS² = 1 + amp²/2, the peak 1 + amp, the smallest 1 − amp.
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(l.coil_rms[j], std::sqrt(1.0 + amp * amp / 2.0), 1e-13);
  EXPECT_NEAR(l.coil_max, 1.0 + amp, amp * (1 - std::cos(std::numbers::pi / N)) + 1e-15);
  EXPECT_NEAR(l.coil_min, 1.0 - amp, amp * (1 - std::cos(std::numbers::pi / N)) + 1e-15);
  EXPECT_DOUBLE_EQ(l.headroom, rotor.saturation.i_max - l.coil_max);
  EXPECT_FALSE(l.saturates);
  EXPECT_DOUBLE_EQ(l.saturation_margin, std::min(l.headroom, l.coil_min));
  // Inside the clearance: no contact.
  EXPECT_EQ(l.contact_fraction, 0.0);
  EXPECT_EQ(l.contact_force_peak, 0.0);
  EXPECT_EQ(l.penetration_peak, 0.0);
}

TEST(BearingLoads, SmallOrbitMagnetForceIsTheLinearisedStiffness) {
  RotorParams rotor;
  const ControllerGains pd{ControllerKind::pd, 1.255, 0.0, 0.0, 0.045};
  const double A = 1e-5, w = 0.4;
  std::vector<double> tau;
  std::vector<State> s;
  circle(A, w, 64, 1, tau, s);
  // F ≈ −(p − 1 − α/2) x − d x' (docs/model.md): on a circle its modulus is constant.
  const double linear = A * std::hypot(linear_stiffness(rotor, pd.p), pd.d * w);
  EXPECT_NEAR(bearing_loads(rotor, pd, w, tau, s).magnet_force_peak, linear, 1e-4 * linear);
}

TEST(BearingLoads, CircularWhirlInTheAuxiliaryBearing) {
  RotorParams rotor;  // Kc 0.2, μ 0.3, c 0.5
  const ControllerGains pd{ControllerKind::pd, 1.255, 0.0, 0.0, 0.045};
  const double r = 0.62, w = 0.5;
  std::vector<double> tau;
  std::vector<State> s;
  circle(r, w, 64, 2, tau, s);
  const BearingLoads l = bearing_loads(rotor, pd, w, tau, s);
  const double eps = r - rotor.clearance;
  EXPECT_NEAR(l.penetration_peak, eps, 1e-14);
  EXPECT_EQ(l.contact_fraction, 1.0);
  EXPECT_NEAR(l.contact_force_peak, rotor.Kc * eps * std::sqrt(1 + rotor.mu * rotor.mu), 1e-14);
  // Friction μ Kc ε against a forward whirl of speed r w: power −μ Kc ε r w.
  EXPECT_NEAR(l.friction_power_mean, -rotor.mu * rotor.Kc * eps * r * w, 1e-14);
  EXPECT_NEAR(l.friction_power_peak, rotor.mu * rotor.Kc * eps * r * w, 1e-14);
  EXPECT_NEAR(penetration_from_radius(rotor, r), eps, 1e-15);
  EXPECT_NEAR(contact_force_from_radius(rotor, r), l.contact_force_peak, 1e-14);
  EXPECT_EQ(penetration_from_radius(rotor, 0.3), 0.0);
}

// The margin is zero exactly when a saturating amplifier clips: a quiet, well-damped orbit (p = 1.8, d = 0.3,
// Ω = 0.3: r ≈ 0.028, coil demand ≈ 1 ± 0.05, no contact) with i_max = 1.3, above every demand of the run and of
// its transient, has no events at all; with i_max = 1.04, below its peak demand, the integrator locates clip
// events, and the margin is 0.
TEST(BearingLoads, SaturationMarginIsZeroExactlyWhenTheClipEventsFire) {
  const ControllerGains pd{ControllerKind::pd, 1.8, 0.0, 0.0, 0.3};
  SweepSettings settings;
  settings.keep_series = true;
  settings.simulation.transient_periods = 300;
  settings.simulation.section_points = 16;
  for (double i_max : {1.3, 1.04}) {
    RotorParams rotor;
    rotor.saturation.enabled = true;
    rotor.saturation.i_max = i_max;
    const double Omega = 0.3;
    const SpeedResult speed = analyse_speed(rotor, pd, Omega, State::Zero(), settings);
    ASSERT_FALSE(speed.series.empty()) << speed.classification.response.label() << " " << speed.classification.evidence;
    ASSERT_LT(speed.max_radius, rotor.clearance);  // no contact events
    const BearingLoads l = bearing_loads(rotor, pd, Omega, speed.series_tau, speed.series);
    EXPECT_EQ(l.saturation_margin == 0.0, speed.stats.events > 0) << "i_max " << i_max;
    EXPECT_EQ(l.saturates, speed.stats.events > 0) << "i_max " << i_max;
    if (i_max > 1.1) {
      EXPECT_NEAR(l.saturation_margin, i_max - l.coil_max, 1e-15);
    }
  }
}

// A sweep speed keeps only its section points; one period run from the first of them must give the loads of the
// period-1 attractor the recorded series shows (the same samples, up to the integration's tolerance).
TEST(BearingLoads, ShortRunFromASectionPointReproducesTheAttractorsLoads) {
  const ControllerGains tvs{ControllerKind::tvs, 0.0, 1.8, 0.05, 0.045};
  SweepSettings settings;
  settings.keep_series = true;
  settings.simulation.section_points = 8;
  RotorParams rotor;
  const double Omega = 0.55;
  const SpeedResult speed = analyse_speed(rotor, tvs, Omega, State::Zero(), settings);
  ASSERT_EQ(speed.classification.response.label(), "period-1");
  const BearingLoads recorded = bearing_loads(rotor, tvs, Omega, speed.series_tau, speed.series);
  const BearingLoads rerun = orbit_loads(rotor, tvs, Omega, speed.section.front(), 1, settings.simulation);
  EXPECT_EQ(rerun.samples, settings.simulation.samples_per_period);
  EXPECT_NEAR(rerun.coil_max, recorded.coil_max, 1e-6);
  EXPECT_NEAR(rerun.coil_min, recorded.coil_min, 1e-6);
  EXPECT_NEAR(rerun.coil_rms[0], recorded.coil_rms[0], 1e-6);
  EXPECT_NEAR(rerun.magnet_force_peak, recorded.magnet_force_peak, 1e-6);
}

}  // namespace
}  // namespace whirl
