#include "analysis/shooting.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "golden.hpp"
#include "integrate/flow.hpp"

namespace whirl {
namespace {

// x'' + 2ζω0 x' + ω0² x = F cos Ωt as a guard-free hybrid system with its own Jacobian, so that it runs
// through the same shooting, variational equations and integrator as the rotor.
struct LinearOscillator {
  static constexpr int dim = 2;
  using Vector = Eigen::Vector2d;
  using Mode = std::uint32_t;
  static constexpr int guard_count = 0;
  using Guards = std::array<double, 0>;
  double zeta, omega0, F, Omega;
  Eigen::Matrix2d A() const {
    Eigen::Matrix2d a;
    a << 0.0, 1.0, -omega0 * omega0, -2.0 * zeta * omega0;
    return a;
  }
  Vector derivative(double t, const Vector& y, Mode) const { return A() * y + Vector(0.0, F * std::cos(Omega * t)); }
  Eigen::Matrix2d jacobian(double, const Vector&, Mode) const { return A(); }
  void guards(double, const Vector&, Guards&) const {}
  Mode mode_at(double, const Vector&) const { return 0; }
  static bool is_terminal(int) { return false; }
  static bool may_graze(const Guards&, const Guards&, const Vector&, const Vector&, double) { return false; }
};

SolverSettings tight() {
  SolverSettings solver;
  solver.rtol = 1e-12;
  solver.atol = 1e-14;
  return solver;
}

TEST(Shooting, LinearOscillatorConvergesInOneIterationWithExactMultipliers) {
  const LinearOscillator system{0.05, 1.0, 0.5, 1.3};
  const double T = 2.0 * std::numbers::pi / system.Omega;
  ShootingSettings unclipped;
  unclipped.max_step = 1e3;  // no guard on the update: the exact Newton step is what is tested
  const auto orbit = shoot_orbit(system, 0.0, T, Eigen::Vector2d::Zero(), 1, tight(), unclipped);
  ASSERT_TRUE(orbit.converged);
  // The section map is affine: one Newton update lands on its fixed point.
  EXPECT_EQ(orbit.iterations, 1);
  // The steady response x = Re(F e^{iΩt} H), H = 1/(ω0² − Ω² + 2iζω0Ω), at t = 0.
  const std::complex<double> H = 1.0 / std::complex<double>(system.omega0 * system.omega0 - system.Omega * system.Omega,
                                                            2.0 * system.zeta * system.omega0 * system.Omega);
  EXPECT_NEAR(orbit.points[0][0], system.F * H.real(), 1e-10);
  EXPECT_NEAR(orbit.points[0][1], (std::complex<double>(0.0, system.Omega) * H).real() * system.F, 1e-10);
  // Multipliers exp(λT), λ = −ζω0 ± iω0√(1 − ζ²): a conjugate pair, matched in either order.
  const double wd = system.omega0 * std::sqrt(1.0 - system.zeta * system.zeta);
  const std::complex<double> mu = std::exp(std::complex<double>(-system.zeta * system.omega0, wd) * T);
  ASSERT_EQ(orbit.multipliers.size(), 2u);
  const auto& m = orbit.multipliers;
  const double direct = std::max(std::abs(m[0] - mu), std::abs(m[1] - std::conj(mu)));
  const double swapped = std::max(std::abs(m[1] - mu), std::abs(m[0] - std::conj(mu)));
  EXPECT_LT(std::min(direct, swapped), 1e-10);
  EXPECT_GT(std::abs(mu.imag()), 0.1);  // a genuinely complex pair, not a degenerate case
  EXPECT_NEAR(orbit.max_multiplier, std::exp(-system.zeta * system.omega0 * T), 1e-10);
  // The whole monodromy matrix is exp(AT) = e^{−ζω0T} [cos(ωd T) I + sin(ωd T)/ωd (A + ζω0 I)].
  const double s = system.zeta * system.omega0;
  const Eigen::Matrix2d expected =
      std::exp(-s * T) * (std::cos(wd * T) * Eigen::Matrix2d::Identity() +
                          std::sin(wd * T) / wd * (system.A() + s * Eigen::Matrix2d::Identity()));
  EXPECT_LT((orbit.monodromy - expected).cwiseAbs().maxCoeff(), 1e-10);
}

// Central differences of the rotor's n-fold section map, with the plain (non-variational) flow.
Eigen::Matrix4d finite_difference_monodromy(const RotorSystem& system, const State& P, int n,
                                            const SolverSettings& solver) {
  const double period = forcing_period(system.Omega());
  auto map = [&](State s) {
    for (int k = 0; k < n; ++k) {
      const FlowResult r = flow(system, k * period, s, period, solver, false);
      EXPECT_EQ(r.outcome, Outcome::running);
      s = r.end;
    }
    return s;
  };
  Eigen::Matrix4d M;
  const double h = 1e-6;
  for (int j = 0; j < 4; ++j) {
    State plus = P, minus = P;
    plus[j] += h;
    minus[j] -= h;
    M.col(j) = (map(plus) - map(minus)) / (2.0 * h);
  }
  return M;
}

struct VariationalCheck {
  double matrix_difference, multiplier_difference;
  PeriodicOrbit orbit;
};

VariationalCheck check_against_finite_differences(const std::string& controller, double Omega, int n,
                                                  bool crosses_contact) {
  const std::vector<State> golden = golden::points(controller, Omega);
  EXPECT_EQ(static_cast<int>(golden.size()), n);
  const RotorSystem system(RotorParams{}, golden::gains(controller), Omega);
  VariationalCheck check;
  check.orbit = shoot_periodic_orbit(system, 0.0, golden.front(), n, tight());
  EXPECT_TRUE(check.orbit.converged);
  if (crosses_contact) {
    EXPECT_GT(check.orbit.stats.events, 0) << "the orbit must enter and leave contact";
  } else {
    EXPECT_GT(check.orbit.points.front().head<2>().norm(), RotorParams{}.clearance) << "the orbit must rub";
  }
  const Eigen::Matrix4d fd = finite_difference_monodromy(system, check.orbit.points.front(), n, tight());
  check.matrix_difference = (check.orbit.monodromy - fd).cwiseAbs().maxCoeff();
  const auto fd_multipliers = sorted_eigenvalues(fd);
  check.multiplier_difference = 0.0;
  for (int i = 0; i < 4; ++i)
    check.multiplier_difference =
        std::max(check.multiplier_difference, std::abs(check.orbit.multipliers[i] - fd_multipliers[i]));
  return check;
}

// The contact force is continuous at ε = 0, so the variational state needs no jump at located events:
// the variational monodromy equals finite differences of the section map through contact.
TEST(Shooting, VariationalMultipliersMatchFiniteDifferencesThroughContactPeriodFive) {
  const VariationalCheck c = check_against_finite_differences("pd", 0.475, 5, true);
  EXPECT_LT(c.matrix_difference, 1e-6);
  EXPECT_LT(c.multiplier_difference, 1e-6);
  EXPECT_EQ(c.orbit.minimal_period, 5);
  EXPECT_NEAR(c.orbit.max_multiplier, 0.860195, 2e-6);  // golden: finite-difference monodromy, RK4
  EXPECT_LT(golden::cyclic_distance(c.orbit.points, golden::points("pd", 0.475)), 1e-6);
}

// Ω = 0.42 is a full annular rub (always in contact, no events): this checks the contact branch's own
// Jacobian, friction included, where the 0.475 case checks the crossings.
TEST(Shooting, VariationalMultipliersMatchFiniteDifferencesOnTheAnnularRubPeriodOne) {
  const VariationalCheck c = check_against_finite_differences("pd", 0.42, 1, false);
  EXPECT_LT(c.matrix_difference, 1e-6);
  EXPECT_LT(c.multiplier_difference, 1e-6);
  EXPECT_NEAR(c.orbit.max_multiplier, 0.997859, 2e-6);
  // The 1:2 resonance neighbourhood of docs/numerics.md: a complex pair just inside the circle near −1.
  EXPECT_NEAR(c.orbit.multipliers[0].real(), -0.998, 2e-3);
  EXPECT_GT(std::abs(c.orbit.multipliers[0].imag()), 1e-4);
  EXPECT_LT((c.orbit.points.front() - golden::points("pd", 0.42).front()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Shooting, MultipliersListLargestModulusFirstThenRealThenImaginaryPart) {
  using C = std::complex<double>;
  // Shuffled: a conjugate pair of modulus 5, a real ±2 pair and a small real one.
  std::vector<C> values = {C(0.5, 0), C(-2, 0), C(3, -4), C(2, 0), C(3, 4)};
  sort_multipliers(values);
  const std::vector<C> expected = {C(3, 4), C(3, -4), C(2, 0), C(-2, 0), C(0.5, 0)};
  EXPECT_EQ(values, expected);
  // sorted_eigenvalues lists a matrix's eigenvalues the same way: diag(−2, 0.5) ⊕ rotation-scaling [[3, −4], [4, 3]].
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M(0, 0) = -2, M(1, 1) = 0.5, M(2, 2) = 3, M(2, 3) = -4, M(3, 2) = 4, M(3, 3) = 3;
  const std::vector<C> eig = sorted_eigenvalues(M);
  ASSERT_EQ(eig.size(), 4U);
  EXPECT_NEAR(eig[0].real(), 3, 1e-12);
  EXPECT_NEAR(eig[0].imag(), 4, 1e-12);
  EXPECT_NEAR(eig[1].imag(), -4, 1e-12);
  EXPECT_NEAR(eig[2].real(), -2, 1e-12);
  EXPECT_NEAR(eig[3].real(), 0.5, 1e-12);
}

}  // namespace
}  // namespace whirl
