#include "model/forcing.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace whirl {
namespace {

constexpr double ulp_at_one = 2.220446049250313e-16;

TEST(SmallAngleSincos, AgreesWithTheLibraryToAboutAnUlpOverAQuarterTurn) {
  double worst = 0.0;
  for (int i = -20000; i <= 20000; ++i) {
    const double x = (std::numbers::pi / 2.0) * i / 20000.0;
    double s, c;
    small_angle_sincos(x, series_terms(std::abs(x)), s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LE(worst, 2.0 * ulp_at_one);
}

TEST(SmallAngleSincos, FewerTermsForSmallerAnglesAtTheSameAccuracy) {
  EXPECT_EQ(series_terms(1e-5), 1);
  EXPECT_EQ(series_terms(0.04), 4);  // a Dopri5 step at the default tolerance, Ω h ≈ 0.04
  EXPECT_EQ(series_terms(std::numbers::pi / 2.0), 10);
  EXPECT_EQ(series_terms(3.0), max_series_terms);
  // Just inside each limit the truncated series still agrees with the library (relative to sin x ~ x).
  for (int m = 1; m <= max_series_terms; ++m) {
    const double x = series_limits[m - 1];
    ASSERT_EQ(series_terms(x), m);
    double s, c;
    small_angle_sincos(x, m, s, c);
    EXPECT_LE(std::abs(s - std::sin(x)), 2.0 * ulp_at_one * std::max(x, 0.5)) << m << " terms";
    EXPECT_LE(std::abs(c - std::cos(x)), 2.0 * ulp_at_one) << m << " terms";
  }
}

TEST(StagePhases, RotatedPhasesMatchTheLibraryAtEveryStageFarFromTheOrigin) {
  // Late in a long run (Ωτ ≈ 3,500 rad): the rotation from the step's start loses nothing to the size of τ.
  const double Omega = 0.35, t0 = 1.0e4, h = 0.12;
  const std::array<double, 5> nodes{0.2, 0.3, 0.8, 8.0 / 9.0, 1.0};
  const auto phases = stage_phases(Omega, forcing_phase(Omega, t0), h, nodes);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ForcingPhase expected = forcing_phase(Omega, t0 + nodes[i] * h);
    EXPECT_EQ(phases[i].tau, expected.tau);
    // The library's own argument Ωτ is rounded to ≈ 4.5e-13 here, so agreement to 1e-12 is exact.
    EXPECT_NEAR(phases[i].cos, expected.cos, 1e-12);
    EXPECT_NEAR(phases[i].sin, expected.sin, 1e-12);
    EXPECT_NEAR(phases[i].cos * phases[i].cos + phases[i].sin * phases[i].sin, 1.0, 4.0 * ulp_at_one);
  }
}

TEST(StagePhases, NearTheOriginTheyAgreeToRounding) {
  const double Omega = 1.3, t0 = 0.7, h = -0.9;  // a backward step, Ω|h| close to the rotation limit
  const std::array<double, 3> nodes{0.1, 0.5, 1.0};
  const auto phases = stage_phases(Omega, forcing_phase(Omega, t0), h, nodes);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ForcingPhase expected = forcing_phase(Omega, t0 + nodes[i] * h);
    EXPECT_NEAR(phases[i].cos, expected.cos, 4.0 * ulp_at_one);
    EXPECT_NEAR(phases[i].sin, expected.sin, 4.0 * ulp_at_one);
  }
  // A step longer than a quarter turn falls back to the library at every stage: identical values.
  const auto far = stage_phases(Omega, forcing_phase(Omega, t0), 2.0, nodes);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ForcingPhase expected = forcing_phase(Omega, t0 + nodes[i] * 2.0);
    EXPECT_EQ(far[i].cos, expected.cos);
    EXPECT_EQ(far[i].sin, expected.sin);
  }
}

}  // namespace
}  // namespace whirl
