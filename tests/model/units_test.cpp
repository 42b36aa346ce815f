// The example machine's scales and the conversions there and back (docs/model.md, "State and units").
#include "model/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace whirl {
namespace {

PhysicalUnits example() {  // reports/paper.toml's machine: 4 Km i_b² / (m g0³) = 1e5
  PhysicalUnits u;
  u.g0 = 0.5e-3, u.m = 10.0, u.i_b = 2.0;
  u.omega_n = PhysicalUnits::omega_n_from_Km(7.8125e-6, u.m, u.g0, u.i_b);
  return u;
}

TEST(Units, OmegaNFromKmAndBack) {
  const PhysicalUnits u = example();
  EXPECT_NEAR(u.omega_n, std::sqrt(1e5), 1e-13 * u.omega_n);
  EXPECT_NEAR(u.Km(), 7.8125e-6, 1e-15 * 7.8125e-6 * 8);
  EXPECT_NEAR(PhysicalUnits::omega_n_from_Km(u.Km(), u.m, u.g0, u.i_b), u.omega_n, 1e-14 * u.omega_n);
}

TEST(Units, ScalesAreTheModelsNondimensionalisation) {
  const PhysicalUnits u = example();
  EXPECT_NEAR(u.force_scale(), 500.0, 1e-10);   // m ω_n² g0 = 10 · 1e5 · 5e-4
  EXPECT_NEAR(u.stiffness_scale(), 1e6, 1e-6);  // m ω_n²: the negative stiffness of the magnet pair
  EXPECT_NEAR(u.rpm(1.0), std::sqrt(1e5) * 60.0 / (2.0 * std::numbers::pi), 1e-9);
  EXPECT_NEAR(u.rpm(1.0), 3019.7527, 1e-4);
  EXPECT_NEAR(u.hz(1.0) * 60.0, u.rpm(1.0), 1e-9);
  EXPECT_DOUBLE_EQ(u.micrometres(0.5), 250.0);  // the clearance c = 0.5 g0
  EXPECT_DOUBLE_EQ(u.amperes(3.0), 6.0);        // i_max = 3 i_b
  EXPECT_NEAR(u.seconds(2.0 * std::numbers::pi), 2.0 * std::numbers::pi / u.omega_n, 1e-18);
  EXPECT_NEAR(u.power_scale(), 500.0 * 0.5e-3 * u.omega_n, 1e-10);  // force × g0 ω_n
}

TEST(Units, RoundTripsWithinOneRounding) {
  // Nondimensional → physical → nondimensional: one multiplication and one division by the same scale, so the
  // value comes back to within one unit in the last place, and exactly for most values.
  const PhysicalUnits u = example();
  int exact = 0, total = 0;
  for (int k = 1; k <= 2000; ++k) {
    const double v = 0.001 * k + 1e-7 * k * k;
    const double back[] = {u.Omega_from_rpm(u.rpm(v)), u.x_from_micrometres(u.micrometres(v)),
                           u.tau_from_seconds(u.seconds(v)), u.F_from_newtons(u.newtons(v)),
                           u.i_from_amperes(u.amperes(v))};
    for (double b : back) {
      EXPECT_LE(std::fabs(b - v), std::nextafter(v, 2 * v) - v) << v;
      exact += b == v;
      ++total;
    }
  }
  EXPECT_GT(exact, total * 8 / 10);
  // The scales whose factors are powers of two round-trip exactly every time.
  for (int k = 1; k <= 2000; ++k) EXPECT_EQ(u.i_from_amperes(u.amperes(0.37 * k)), 0.37 * k);
}

}  // namespace
}  // namespace whirl
