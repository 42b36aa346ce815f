#include "analysis/mathieu.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "analysis/periodic_orbit.hpp"

namespace whirl {
namespace {

constexpr double pi = std::numbers::pi;

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

ControllerGains tvs(double P1, double P2, double d) {
  ControllerGains g;
  g.kind = ControllerKind::tvs;
  g.P1 = P1;
  g.P2 = P2;
  g.d = d;
  return g;
}

ControllerGains pd(double p, double d) {
  ControllerGains g;
  g.kind = ControllerKind::pd;
  g.p = p;
  g.d = d;
  return g;
}

// docs/model.md's magnet forces written out again, independently of the code under test.
Eigen::Vector2d design_magnet_force(const RotorParams& rotor, const ControllerGains& g, double Omega, double tau,
                                    const Eigen::Vector4d& s) {
  const double Kp = g.kind == ControllerKind::pd ? g.p : g.P1 + g.P2 * std::cos(Omega * tau);
  const double ix = -(Kp * s[0] + g.d * s[2]), iy = -(Kp * s[1] + g.d * s[3]);
  const auto coil = [&](double current) {
    return rotor.saturation.enabled ? std::clamp(current, 0.0, rotor.saturation.i_max) : current;
  };
  const double F1x = 0.25 * std::pow(coil(1 - ix) / (1 + s[0]), 2), F2x = 0.25 * std::pow(coil(1 + ix) / (1 - s[0]), 2);
  const double F1y = 0.25 * std::pow(coil(1 - iy) / (1 + s[1]), 2), F2y = 0.25 * std::pow(coil(1 + iy) / (1 - s[1]), 2);
  return {F2x - F1x + rotor.alpha * s[0] * (F1y + F2y), F2y - F1y + rotor.alpha * s[1] * (F1x + F2x)};
}

TEST(Mathieu, LinearisationMatchesFiniteDifferencesOfTheDesignForces) {
  RotorParams rotor;
  rotor.alpha = 0.15;
  const ControllerGains g = tvs(1.80, 0.05, 0.045);
  const double Omega = 0.9, h = 1e-6;
  for (double tau : {0.0, 1.3, 4.2}) {
    const Eigen::Matrix4d A = linearised_matrix(rotor, g, Omega, tau);
    Eigen::Matrix4d expected = Eigen::Matrix4d::Zero();
    expected(0, 2) = expected(1, 3) = 1.0;
    for (int j = 0; j < 4; ++j) {
      const Eigen::Vector4d e = Eigen::Vector4d::Unit(j) * h;
      const Eigen::Vector2d column =
          (design_magnet_force(rotor, g, Omega, tau, e) - design_magnet_force(rotor, g, Omega, tau, -e)) / (2 * h);
      expected(2, j) = column[0];
      expected(3, j) = column[1];
    }
    EXPECT_LT((A - expected).cwiseAbs().maxCoeff(), 1e-8) << "tau = " << tau << "\nA =\n"
                                                          << A << "\nFD =\n"
                                                          << expected;
    // The stiffness the rest of whirl uses: k = Kp − 1 − α/2.
    const double Kp = g.P1 + g.P2 * std::cos(Omega * tau);
    EXPECT_NEAR(A(2, 0), -linear_stiffness(rotor, Kp), 1e-15);
    EXPECT_NEAR(A(3, 3), -g.d, 1e-15);
  }
  // Saturation that clips the bias current itself (i_max < 1) freezes the control: only the magnets'
  // negative stiffness and the coupling remain.
  rotor.saturation = {true, 0.8};
  const Eigen::Matrix4d A = linearised_matrix(rotor, g, Omega, 0.0);
  Eigen::Matrix4d expected = Eigen::Matrix4d::Zero();
  expected(0, 2) = expected(1, 3) = 1.0;
  for (int j = 0; j < 4; ++j) {
    const Eigen::Vector4d e = Eigen::Vector4d::Unit(j) * h;
    const Eigen::Vector2d column =
        (design_magnet_force(rotor, g, Omega, 0.0, e) - design_magnet_force(rotor, g, Omega, 0.0, -e)) / (2 * h);
    expected.block<2, 1>(2, j) = column;
  }
  EXPECT_LT((A - expected).cwiseAbs().maxCoeff(), 1e-8) << "A =\n" << A << "\nFD =\n" << expected;
  EXPECT_NEAR(A(2, 0), 0.64 * (1 + rotor.alpha / 2), 1e-12);
}

TEST(Mathieu, PdMultipliersEqualExponentialsOfTheAnalyticEigenvalues) {
  struct Case {
    double p, d, alpha, Omega;
  };
  // Underdamped (the study's PD and pd-mean), overdamped, and an unstable one (p < 1 + α/2).
  for (const Case c : {Case{1.255, 0.045, 0.15, 0.1}, Case{1.80, 0.045, 0.15, 0.55}, Case{1.3, 1.5, 0.1, 1.7},
                       Case{1.02, 0.045, 0.15, 2.0}}) {
    RotorParams rotor;
    rotor.alpha = c.alpha;
    const MathieuResult result = mathieu_check(rotor, pd(c.p, c.d), c.Omega);
    const double k = linear_stiffness(rotor, c.p), T = 2 * pi / c.Omega;
    const std::complex<double> root = std::sqrt(std::complex<double>(c.d * c.d - 4 * k));
    std::vector<std::complex<double>> exact;
    for (const std::complex<double> lambda : {(-c.d + root) / 2.0, (-c.d - root) / 2.0}) {
      exact.push_back(std::exp(lambda * T));  // once for x, once for y
      exact.push_back(std::exp(lambda * T));
    }
    std::vector<std::complex<double>> computed(result.multipliers.begin(), result.multipliers.end());
    const auto by_value = [](std::complex<double> l, std::complex<double> r) {
      return l.real() != r.real() ? l.real() < r.real() : l.imag() < r.imag();
    };
    std::sort(exact.begin(), exact.end(), by_value);
    std::sort(computed.begin(), computed.end(), by_value);
    double worst = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double relative = std::abs(computed[i] - exact[i]) / std::max(1.0, std::abs(exact[i]));
      worst = std::max(worst, relative);
      EXPECT_LT(relative, 1e-10) << "p = " << c.p << " d = " << c.d << " Omega = " << c.Omega << ": " << computed[i]
                                 << " vs " << exact[i];
    }
    RecordProperty("p_" + scientific(c.p) + "_Omega_" + scientific(c.Omega), scientific(worst));
    EXPECT_EQ(result.stable, k > 0);
    EXPECT_DOUBLE_EQ(result.max_abs, std::abs(result.multipliers[0]));
  }
}

// One order for every multiplier list: the chart's are the shooting's order of the same monodromy's eigenvalues.
TEST(Mathieu, MultipliersAreInTheShootingOrder) {
  RotorParams rotor;
  for (const ControllerGains& g : {pd(1.255, 0.045), tvs(1.80, 0.05, 0.045)})
    for (double Omega : {0.55, 1.7}) {
      const MathieuResult result = mathieu_check(rotor, g, Omega);
      const std::vector<std::complex<double>> expected = sorted_eigenvalues(result.monodromy);
      for (int i = 0; i < 4; ++i) EXPECT_EQ(result.multipliers[i], expected[i]) << "Omega = " << Omega << ", i = " << i;
    }
}

TEST(Mathieu, TvsMonodromyIsConvergedToRoundoffAtTheDefaultStepCount) {
  RotorParams rotor;
  const ControllerGains g = tvs(1.80, 0.05, 0.045);
  for (double Omega : {0.1, 0.55, 1.7, 2.0}) {
    const int steps = monodromy_steps(rotor, g, Omega);
    const Eigen::Matrix4d coarse = monodromy_matrix(rotor, g, Omega, 0);
    EXPECT_EQ(coarse, monodromy_matrix(rotor, g, Omega, steps));
    const Eigen::Matrix4d fine = monodromy_matrix(rotor, g, Omega, 2 * steps);
    const Eigen::Matrix4d half = monodromy_matrix(rotor, g, Omega, (steps + 1) / 2);
    const double error = (coarse - fine).cwiseAbs().maxCoeff();
    const double error_half = (half - fine).cwiseAbs().maxCoeff();
    EXPECT_LT(error, 1e-12) << "Omega = " << Omega << " steps = " << steps;
    // Order 8: halving the step count costs ~2⁸ unless both are already at roundoff.
    EXPECT_TRUE(error_half < 1e-11 || error_half > 100 * error) << error_half << " vs " << error;
    RecordProperty("Omega_" + scientific(Omega), std::to_string(steps) + " steps, error " + scientific(error) +
                                                     ", at half the steps " + scientific(error_half));
  }
}

// Boundary of the undamped principal tongue by bisection on δ: unstable where max|μ| > 1 + 1e-7 (inside
// the stable band the multipliers sit on the unit circle, so |μ| = 1 up to roundoff).
double tongue_edge(double epsilon, double stable_delta, double unstable_delta) {
  RotorParams rotor;
  rotor.alpha = 0.0;
  const auto unstable = [&](double delta) {
    return mathieu_check(rotor, tvs(1.0 + delta, epsilon, 0.0), 1.0).max_abs > 1.0 + 1e-7;
  };
  EXPECT_FALSE(unstable(stable_delta));
  EXPECT_TRUE(unstable(unstable_delta));
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (stable_delta + unstable_delta);
    (unstable(middle) ? unstable_delta : stable_delta) = middle;
  }
  return 0.5 * (stable_delta + unstable_delta);
}

// Hill's method for ẍ + (δ + ε cos t)x = 0: the 4π-periodic solutions Σ a_n cos((2n+1)t/2) (lower edge) and
// Σ b_n sin((2n+1)t/2) (upper edge) exist where δ is an eigenvalue of a symmetric tridiagonal matrix.
double hill_edge(double epsilon, bool upper) {
  constexpr int terms = 40;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(terms, terms);
  for (int n = 0; n < terms; ++n) {
    M(n, n) = std::pow((2 * n + 1) / 2.0, 2);
    if (n + 1 < terms) M(n, n + 1) = M(n + 1, n) = -epsilon / 2;
  }
  M(0, 0) += upper ? epsilon / 2 : -epsilon / 2;
  const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
  return eigenvalues[0];  // ascending: the branch through 1/4
}

TEST(Mathieu, UndampedPrincipalTongueMatchesSeriesAndHillDeterminant) {
  // Ω = 1, α = 0, d = 0, P1 = 1 + δ, P2 = ε turns the linearisation into ẍ + (δ + ε cos τ)x = 0.
  for (double epsilon : {0.01, 0.1, 0.3}) {
    const double lower = tongue_edge(epsilon, 0.25 - 0.75 * epsilon, 0.25);
    const double upper = tongue_edge(epsilon, 0.25 + 0.75 * epsilon, 0.25);
    const double e2 = epsilon * epsilon, e3 = e2 * epsilon;
    // First order, 1/4 ∓ ε/2: off by the second-order term −ε²/8.
    EXPECT_NEAR(lower, 0.25 - epsilon / 2, 1.2 * e2 / 8);
    EXPECT_NEAR(upper, 0.25 + epsilon / 2, 1.2 * e2 / 8);
    // Second order, 1/4 ∓ ε/2 − ε²/8: off by the third-order term ±ε³/32.
    EXPECT_NEAR(lower, 0.25 - epsilon / 2 - e2 / 8, 1.2 * e3 / 32 + 1e-12);
    EXPECT_NEAR(upper, 0.25 + epsilon / 2 - e2 / 8, 1.2 * e3 / 32 + 1e-12);
    // The converged reference, at every ε.
    EXPECT_NEAR(lower, hill_edge(epsilon, false), 1e-10);
    EXPECT_NEAR(upper, hill_edge(epsilon, true), 1e-10);
    RecordProperty("edges_eps_" + scientific(epsilon),
                   "lower " + scientific(lower) + " upper " + scientific(upper) + "; vs Hill " +
                       scientific(lower - hill_edge(epsilon, false)) + ", " +
                       scientific(upper - hill_edge(epsilon, true)) + "; vs 1st order " +
                       scientific(lower - (0.25 - epsilon / 2)) + ", " + scientific(upper - (0.25 + epsilon / 2)) +
                       "; vs 2nd order " + scientific(lower - (0.25 - epsilon / 2 - e2 / 8)) + ", " +
                       scientific(upper - (0.25 + epsilon / 2 - e2 / 8)));
  }
}

TEST(Mathieu, StudyTvsGainsAreStableWithTheLargestMultiplierAtThePrincipalTongue) {
  RotorParams rotor;
  rotor.alpha = 0.15;
  const ControllerGains g = tvs(1.80, 0.05, 0.045);
  std::vector<double> Omegas;
  for (int i = 0; i <= 380; ++i) Omegas.push_back(0.1 + 0.005 * i);
  const MathieuSweep sweep = mathieu_sweep(rotor, g, Omegas);
  EXPECT_TRUE(sweep.stable);
  EXPECT_TRUE(sweep.unstable_ranges.empty());
  ASSERT_EQ(sweep.points.size(), Omegas.size());

  const double k = linear_stiffness(rotor, g.P1), tongue = 2 * std::sqrt(k);  // ≈ 1.703
  EXPECT_NEAR(sweep.Omega_at_max, tongue, 0.02);
  // First-order averaging at the tongue centre (time Ωτ): growth P2/(2Ω²) against damping d/(2Ω).
  const double predicted = std::exp(2 * pi * (g.P2 / (2 * tongue * tongue) - g.d / (2 * tongue)));
  EXPECT_NEAR(sweep.max_multiplier, predicted, 3e-3);
  EXPECT_LT(sweep.max_multiplier, 1.0);
  RecordProperty("max_multiplier", scientific(sweep.max_multiplier) + " at Omega " + scientific(sweep.Omega_at_max) +
                                       ", averaging predicts " + scientific(predicted));
}

TEST(Mathieu, StabilityLimitInP2AtThePrincipalTongueIsDampingTimesSpeed) {
  RotorParams rotor;
  rotor.alpha = 0.15;
  const ControllerGains g = tvs(1.80, 0.05, 0.045);
  const double tongue = 2 * std::sqrt(linear_stiffness(rotor, g.P1));
  const std::optional<double> limit = critical_P2(rotor, g, tongue, 0.5);
  ASSERT_TRUE(limit.has_value());
  // First order: the tongue opens when the parametric growth P2/(2Ω²) beats the damping d/(2Ω).
  EXPECT_NEAR(*limit, g.d * tongue, 3e-3);
  EXPECT_GT(*limit, g.P2);  // the study's modulation has a margin
  EXPECT_FALSE(mathieu_check(rotor, tvs(1.80, *limit + 1e-6, 0.045), tongue).stable);
  EXPECT_TRUE(mathieu_check(rotor, tvs(1.80, *limit - 1e-6, 0.045), tongue).stable);
  RecordProperty("critical_P2", scientific(*limit) + " at Omega " + scientific(tongue) + ", first order d*Omega " +
                                    scientific(g.d * tongue));

  EXPECT_EQ(critical_P2(rotor, pd(1.0, 0.045), 1.0), 0.0);     // k < 0: unstable without modulation
  EXPECT_FALSE(critical_P2(rotor, g, 0.5, 0.02).has_value());  // far from any tongue, small P2
}

TEST(Mathieu, SweepMergesAndRefinesUnstableRanges) {
  RotorParams rotor;
  rotor.alpha = 0.15;
  const ControllerGains g = tvs(1.80, 0.12, 0.045);  // beyond the limit: the principal tongue opens
  std::vector<double> Omegas;
  for (int i = 40; i >= 0; --i) Omegas.push_back(1.5 + 0.01 * i);  // descending on purpose
  const MathieuSweep sweep = mathieu_sweep(rotor, g, Omegas);
  EXPECT_FALSE(sweep.stable);
  ASSERT_EQ(sweep.unstable_ranges.size(), 1u);
  const OmegaRange range = sweep.unstable_ranges[0];
  EXPECT_LT(range.lo, 1.703);
  EXPECT_GT(range.hi, 1.703);
  EXPECT_GT(sweep.max_multiplier, 1.0);
  for (const double edge : {range.lo, range.hi}) {
    const double inward = edge == range.lo ? 1.0 : -1.0;
    EXPECT_FALSE(mathieu_check(rotor, g, edge + inward * 1e-8).stable) << edge;
    EXPECT_TRUE(mathieu_check(rotor, g, edge - inward * 1e-8).stable) << edge;
  }
  // An unstable grid edge stays at the grid's edge.
  const MathieuSweep edge_sweep = mathieu_sweep(rotor, g, {1.70, 1.71, 1.90});
  ASSERT_EQ(edge_sweep.unstable_ranges.size(), 1u);
  EXPECT_DOUBLE_EQ(edge_sweep.unstable_ranges[0].lo, 1.70);
  EXPECT_GT(edge_sweep.unstable_ranges[0].hi, 1.71);
  EXPECT_LT(edge_sweep.unstable_ranges[0].hi, 1.90);
}

TEST(Mathieu, StabilityChartShadesThePrincipalTongueAndIgnoresThreadCount) {
  RotorParams rotor;
  rotor.alpha = 0.15;
  const ControllerGains g = tvs(1.80, 0.05, 0.045);
  std::vector<double> Omega, P2;
  for (int i = 0; i < 24; ++i) Omega.push_back(0.1 + 1.9 * i / 23.0);
  for (int i = 0; i < 11; ++i) P2.push_back(0.02 * i);
  const StabilityChart serial = stability_chart(rotor, g, Omega, P2, 1);
  const StabilityChart parallel = stability_chart(rotor, g, Omega, P2, 2);
  ASSERT_EQ(serial.max_abs.size(), Omega.size() * P2.size());
  EXPECT_EQ(serial.max_abs, parallel.max_abs);  // bitwise
  EXPECT_EQ(serial.Omega, Omega);
  EXPECT_EQ(serial.P2, P2);

  // Row P2 = 0 is PD with p = P1: e^{−d·T/2} everywhere.
  for (std::size_t col = 0; col < Omega.size(); ++col)
    EXPECT_NEAR(serial.at(0, col), std::exp(-0.045 * pi / Omega[col]), 1e-10);
  // Cell by cell the same as a single check.
  EXPECT_DOUBLE_EQ(serial.at(7, 20), mathieu_check(rotor, tvs(1.80, P2[7], 0.045), Omega[20]).max_abs);
  // Near Ω ≈ 1.70 (column 19 ≈ 1.67, 20 ≈ 1.75) strong modulation is unstable; at Ω ≈ 1 it is not.
  const auto unstable_at = [&](std::size_t row) { return serial.at(row, 19) > 1.0 || serial.at(row, 20) > 1.0; };
  EXPECT_TRUE(unstable_at(10));
  EXPECT_FALSE(unstable_at(2));
  EXPECT_LT(serial.at(10, 12), 1.0);
}

// The study validates every speed that reaches the check; a speed ≤ 0 or NaN here is a bug, and aborts.
TEST(MathieuDeathTest, ANonPositiveSpeedIsABrokenInvariant) {
  EXPECT_DEATH(mathieu_check(RotorParams{}, ControllerGains{}, 0.0), "internal error .*Omega must be > 0 and finite");
  EXPECT_DEATH(mathieu_check(RotorParams{}, ControllerGains{}, std::nan("")), "internal error .*Omega must be > 0");
}

}  // namespace
}  // namespace whirl
