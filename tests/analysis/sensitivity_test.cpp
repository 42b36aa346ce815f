// The linearised loop's sensitivity (ISO 14839-3): the PD peak against its closed form, the lifted (harmonic)
// sensitivity of the TVS loop against the mean-gain one as P2 → 0, and the zones.
#include "analysis/sensitivity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace whirl {
namespace {

// |S(jω)|² = (ω² + k)² / ((P − k − ω²)² + d² ω²) with k = 1 + α/2. Its only stationary point in u = ω² > 0 is
// u* = (2a(a + k) − k d²) / (2P − d²), a = P − k (docs/model.md's loop); the supremum is the largest of |S| there,
// at ω = 0 (k/a) and at ω → ∞ (1).
double closed_form_peak(double P, double d, double alpha, double& omega) {
  const double k = 1.0 + alpha / 2.0, a = P - k;
  const double u = (2.0 * a * (a + k) - k * d * d) / (2.0 * P - d * d);
  const double at_zero = k / a;
  const double at_u = u > 0 ? (u + k) / std::sqrt((a - u) * (a - u) + d * d * u) : 0.0;
  omega = at_u > at_zero ? std::sqrt(u) : 0.0;
  return std::max({at_zero, at_u, 1.0});
}

TEST(Sensitivity, PdPeakIsTheClosedForm) {
  RotorParams rotor;  // α = 0.15
  for (auto [P, d] : {std::pair{1.255, 0.045}, {1.8, 0.045}, {1.8, 0.6}, {2.5, 1.2}, {1.3, 3.0}}) {
    double omega = 0.0;
    const double expected = closed_form_peak(P, d, rotor.alpha, omega);
    const SensitivityPeak got = sensitivity_peak(rotor, P, d);
    EXPECT_NEAR(got.peak, expected, 1e-9 * expected) << P << " " << d;
    if (omega > 0) {
      EXPECT_NEAR(got.omega, omega, 1e-4) << P << " " << d;
    }
  }
  // At the study's PD gains the loop is barely damped: |S| ≈ 65.8, far into zone D.
  double omega = 0.0;
  EXPECT_NEAR(closed_form_peak(1.255, 0.045, 0.15, omega), 65.8, 0.1);
}

TEST(Sensitivity, ValueIsOneOverOnePlusLoopGain) {
  RotorParams rotor;
  const double k = 1.0 + rotor.alpha / 2, w = 0.7, P = 1.8, d = 0.2;
  const std::complex<double> L = std::complex<double>(P, d * w) / (-w * w - k);
  EXPECT_NEAR(std::abs(sensitivity(rotor, P, d, w) - 1.0 / (1.0 + L)), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(sensitivity(rotor, P, d, 1e6)), 1.0, 1e-6);  // high frequency: the loop opens
}

TEST(Sensitivity, HarmonicSensitivityOfPdIsTheLargestShiftedValue) {
  RotorParams rotor;
  const ControllerGains pd{ControllerKind::pd, 1.4, 0.0, 0.0, 0.3};
  const double Omega = 0.45, w = 0.1;
  double expected = 0.0;
  for (int n = -6; n <= 6; ++n) expected = std::max(expected, std::abs(sensitivity(rotor, 1.4, 0.3, w + n * Omega)));
  EXPECT_NEAR(harmonic_sensitivity_gain(rotor, pd, Omega, w, 6), expected, 1e-12 * expected);
}

TEST(Sensitivity, LiftedPeakTendsToTheMeanGainPeakAsP2Vanishes) {
  RotorParams rotor;
  const double P1 = 1.8, d = 0.3, Omega = 0.7;
  const double mean = sensitivity_peak(rotor, P1, d).peak;
  double previous = std::numeric_limits<double>::infinity();
  for (double P2 : {0.1, 0.01, 1e-3, 1e-4, 0.0}) {
    const ControllerGains tvs{ControllerKind::tvs, 0.0, P1, P2, d};
    const double lifted = harmonic_sensitivity_peak(rotor, tvs, Omega, 8).peak;
    const double gap = std::fabs(lifted - mean);
    EXPECT_LE(gap, previous * (1 + 1e-9) + 1e-12) << P2;
    previous = gap;
    if (P2 <= 1e-4) {
      EXPECT_NEAR(lifted, mean, 2e-3 * mean) << P2;
    }
    if (P2 == 0.0) {
      EXPECT_NEAR(lifted, mean, 1e-9 * mean);
    }
  }
  // And the modulation does change it: at P2 = 0.1 the lifted peak differs from the mean-gain one.
  const ControllerGains tvs{ControllerKind::tvs, 0.0, P1, 0.1, d};
  EXPECT_GT(std::fabs(harmonic_sensitivity_peak(rotor, tvs, Omega, 8).peak - mean), 1e-3 * mean);
}

TEST(Sensitivity, ZonesAreReadAgainstIncreasingLimits) {
  const std::array<double, 3> iso{3, 4, 5};
  EXPECT_EQ(zone_of(1.5, iso), 'A');
  EXPECT_EQ(zone_of(3.0, iso), 'B');
  EXPECT_EQ(zone_of(4.5, iso), 'C');
  EXPECT_EQ(zone_of(5.0, iso), 'D');
  EXPECT_EQ(zone_of(std::numeric_limits<double>::infinity(), iso), 'D');
}

// Each limit on both sides (docs/interfaces.md, [standards]): a value at a limit is in the zone above it.
TEST(Sensitivity, EachZoneLimitBelongsToTheZoneAboveIt) {
  const std::array<double, 3> iso{3.0, 4.0, 5.0};  // ISO 14839-3's |S| limits, the study default
  const char below[] = {'A', 'B', 'C'}, at[] = {'B', 'C', 'D'};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(zone_of(std::nextafter(iso[i], 0.0), iso), below[i]) << iso[i];
    EXPECT_EQ(zone_of(iso[i], iso), at[i]) << iso[i];
    EXPECT_EQ(zone_of(std::nextafter(iso[i], 10.0), iso), at[i]) << iso[i];
  }
  const std::array<double, 3> vibration{0.3, 0.4, 0.5};  // ISO 14839-2's, in fractions of the clearance
  EXPECT_EQ(zone_of(0.3, vibration), 'B');
  EXPECT_EQ(zone_of(std::nextafter(0.3, 0.0), vibration), 'A');
  EXPECT_EQ(zone_of(std::nan(""), iso), 'D');  // an unknown value is never a good zone
}

}  // namespace
}  // namespace whirl
