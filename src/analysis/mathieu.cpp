#include "analysis/mathieu.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "analysis/parallel.hpp"
#include "analysis/periodic_orbit.hpp"
#include "base/bisection.hpp"

#include "base/check.hpp"
#include "model/forces.hpp"

namespace whirl {
namespace {

using Matrix16 = Eigen::Matrix<double, 16, 16>;
using Matrix16x4 = Eigen::Matrix<double, 16, 4>;

constexpr int stages = 4;

// Gauss–Legendre collocation tableau: nodes are the roots of the shifted Legendre polynomial P4, and
// a_ij = ∫₀^{c_i} l_j, b_j = ∫₀¹ l_j for the Lagrange basis l_j on those nodes (computed, not transcribed).
struct GaussLegendre4 {
  Eigen::Vector4d c, b;
  Eigen::Matrix4d a;

  GaussLegendre4() {
    const double inner = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
    const double outer = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(6.0 / 5.0));
    c << (1.0 - outer) / 2.0, (1.0 - inner) / 2.0, (1.0 + inner) / 2.0, (1.0 + outer) / 2.0;
    Eigen::Matrix4d vandermonde, integrated;  // V_ik = c_i^k, W_ik = c_i^{k+1}/(k+1)
    for (int i = 0; i < stages; ++i)
      for (int k = 0; k < stages; ++k) {
        vandermonde(i, k) = std::pow(c[i], k);
        integrated(i, k) = std::pow(c[i], k + 1) / (k + 1);
      }
    const Eigen::Matrix4d basis = vandermonde.inverse();  // column j: monomial coefficients of l_j
    a = integrated * basis;
    for (int j = 0; j < stages; ++j) {
      b[j] = 0.0;
      for (int k = 0; k < stages; ++k) b[j] += basis(k, j) / (k + 1);
    }
  }
};

const GaussLegendre4& tableau() {
  static const GaussLegendre4 table;
  return table;
}

void check_Omega(double Omega) {
  // The study validates every speed that reaches here (exit 2 before any run).
  WHIRL_ASSERT(Omega > 0.0 && std::isfinite(Omega), "mathieu: Omega must be > 0 and finite");
}

// One magnet pair, F1 = ¼(c1/(1 + u))² with c1 = 1 − i and F2 = ¼(c2/(1 − u))² with c2 = 1 + i, differentiated
// at the centre u = 0, i = 0, where both coil currents are 1 — or i_max if saturation clips them there,
// which freezes the current (its derivative vanishes).
struct PairAtCentre {
  double net_du, net_di;  // ∂(F2 − F1)/∂u, ∂(F2 − F1)/∂i
  double sum;             // F1 + F2, what the other axis's coupling α·u·(F1 + F2) multiplies
  double sum_du, sum_di;  // ∂(F1 + F2)/∂u, ∂(F1 + F2)/∂i
};

PairAtCentre pair_at_centre(const RotorParams& rotor) {
  const bool clipped = rotor.saturation.enabled && rotor.saturation.i_max < 1.0;
  const double coil = clipped ? rotor.saturation.i_max : 1.0;
  const double F1 = 0.25 * coil * coil, F2 = F1;
  const double dF1_du = -2.0 * F1, dF2_du = 2.0 * F2;  // d/du of (1 ± u)^−2 at u = 0
  const double dF1_di = clipped ? 0.0 : -0.5 * coil, dF2_di = clipped ? 0.0 : 0.5 * coil;
  return {dF2_du - dF1_du, dF2_di - dF1_di, F1 + F2, dF1_du + dF2_du, dF1_di + dF2_di};
}

// The linear map of one Gauss–Legendre step, S = I + h·Σ b_i K_i with K_i = A_i (I + h Σ_j a_ij K_j).
Eigen::Matrix4d step_map(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau, double h) {
  const GaussLegendre4& gl = tableau();
  std::array<Eigen::Matrix4d, stages> A;
  for (int i = 0; i < stages; ++i) A[i] = linearised_matrix(rotor, gains, Omega, tau + gl.c[i] * h);

  Matrix16 system = Matrix16::Identity();
  Matrix16x4 rhs;
  for (int i = 0; i < stages; ++i) {
    for (int j = 0; j < stages; ++j) system.block<4, 4>(4 * i, 4 * j) -= h * gl.a(i, j) * A[i];
    rhs.block<4, 4>(4 * i, 0) = A[i];
  }
  const Matrix16x4 K = system.partialPivLu().solve(rhs);

  Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
  for (int i = 0; i < stages; ++i) S += h * gl.b[i] * K.block<4, 4>(4 * i, 0);
  return S;
}

MathieuResult from_monodromy(double Omega, const Eigen::Matrix4d& monodromy) {
  MathieuResult result;
  result.Omega = Omega;
  result.monodromy = monodromy;
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(monodromy, false);
  for (int i = 0; i < 4; ++i) result.multipliers[i] = solver.eigenvalues()[i];
  sort_multipliers(result.multipliers);
  result.max_abs = std::abs(result.multipliers[0]);
  result.stable = result.max_abs < 1.0;
  return result;
}

ControllerGains modulated(const ControllerGains& gains, double P2) {
  ControllerGains tvs = gains;
  tvs.kind = ControllerKind::tvs;
  tvs.P1 = gains.mean_gain();
  tvs.P2 = P2;
  return tvs;
}

// The stability boundary between a stable and an unstable Ω, to near machine precision.
double bisect_Omega(const RotorParams& rotor, const ControllerGains& gains, double stable_Omega,
                    double unstable_Omega) {
  for (int iteration = 0; iteration < 60 && std::abs(unstable_Omega - stable_Omega) > 1e-12 * unstable_Omega;
       ++iteration) {
    const double middle = 0.5 * (stable_Omega + unstable_Omega);
    (mathieu_check(rotor, gains, middle).stable ? stable_Omega : unstable_Omega) = middle;
  }
  return 0.5 * (stable_Omega + unstable_Omega);
}

}  // namespace

Eigen::Matrix4d linearised_matrix(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau) {
  const PairAtCentre pair = pair_at_centre(rotor);
  const double Kp = proportional_gain(gains, Omega, tau);
  // Fx = (F2x − F1x)(x, i_x) + α·x·(F1y + F2y)(y, i_y), i_x = −(Kp x + d x'), differentiated at x = y = 0:
  // the own-axis terms plus α·(F1y + F2y) = α/2 on the diagonal; the cross terms carry the factor x = 0.
  const double x0 = 0.0, y0 = 0.0;
  const double stiffness = pair.net_du - pair.net_di * Kp + rotor.alpha * pair.sum;
  const double damping = -pair.net_di * gains.d;
  const double cross_stiffness_xy = rotor.alpha * x0 * (pair.sum_du - pair.sum_di * Kp);
  const double cross_damping_xy = rotor.alpha * x0 * (-pair.sum_di * gains.d);
  const double cross_stiffness_yx = rotor.alpha * y0 * (pair.sum_du - pair.sum_di * Kp);
  const double cross_damping_yx = rotor.alpha * y0 * (-pair.sum_di * gains.d);

  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 2) = 1.0;
  A(1, 3) = 1.0;
  A(2, 0) = stiffness;
  A(2, 1) = cross_stiffness_xy;
  A(2, 2) = damping;
  A(2, 3) = cross_damping_xy;
  A(3, 0) = cross_stiffness_yx;
  A(3, 1) = stiffness;
  A(3, 2) = cross_damping_yx;
  A(3, 3) = damping;
  return A;
}

// Rate bound |λ| of the system plus the modulation's own rate: sets the step so that |ν·h| ≤ 0.4, where the
// 8th-order error constant (~4e-11·(νh)⁹ per step) stays below roundoff.
int monodromy_steps(const RotorParams& rotor, const ControllerGains& gains, double Omega) {
  check_Omega(Omega);
  const double gain = peak_gain_magnitude(gains);
  const double stiffness = gain + 1.0 + std::abs(rotor.alpha);
  const double rate = Omega + std::sqrt(stiffness) + std::abs(gains.d);
  const double period = 2.0 * std::numbers::pi / Omega;
  return std::max(8, static_cast<int>(std::ceil(period * rate / 0.4)));
}

Eigen::Matrix4d monodromy_matrix(const RotorParams& rotor, const ControllerGains& gains, double Omega, int steps) {
  check_Omega(Omega);
  if (steps <= 0) steps = monodromy_steps(rotor, gains, Omega);
  const double period = 2.0 * std::numbers::pi / Omega;
  const double h = period / steps;
  Eigen::Matrix4d Phi = Eigen::Matrix4d::Identity();
  // PD is autonomous: every step has the same map, so one solve serves the whole period.
  const bool autonomous = modulation_amplitude(gains) == 0.0;
  const Eigen::Matrix4d constant_map = autonomous ? step_map(rotor, gains, Omega, 0.0, h) : Eigen::Matrix4d::Identity();
  for (int n = 0; n < steps; ++n) Phi = (autonomous ? constant_map : step_map(rotor, gains, Omega, n * h, h)) * Phi;
  return Phi;
}

MathieuResult mathieu_check(const RotorParams& rotor, const ControllerGains& gains, double Omega) {
  return from_monodromy(Omega, monodromy_matrix(rotor, gains, Omega));
}

MathieuSweep mathieu_sweep(const RotorParams& rotor, const ControllerGains& gains, const std::vector<double>& Omegas) {
  MathieuSweep sweep;
  sweep.points.reserve(Omegas.size());
  for (double Omega : Omegas) sweep.points.push_back(mathieu_check(rotor, gains, Omega));

  for (const MathieuResult& point : sweep.points) {
    sweep.stable = sweep.stable && point.stable;
    if (point.max_abs > sweep.max_multiplier) {
      sweep.max_multiplier = point.max_abs;
      sweep.Omega_at_max = point.Omega;
    }
  }

  std::vector<std::size_t> order(sweep.points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t l, std::size_t r) { return sweep.points[l].Omega < sweep.points[r].Omega; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const MathieuResult& point = sweep.points[order[k]];
    if (point.stable) continue;
    const bool opens = k == 0 || sweep.points[order[k - 1]].stable;
    const bool closes = k + 1 == order.size() || sweep.points[order[k + 1]].stable;
    if (opens) {
      const double lo =
          k == 0 ? point.Omega : bisect_Omega(rotor, gains, sweep.points[order[k - 1]].Omega, point.Omega);
      sweep.unstable_ranges.push_back({lo, point.Omega});
    }
    if (closes && k + 1 < order.size())
      sweep.unstable_ranges.back().hi = bisect_Omega(rotor, gains, sweep.points[order[k + 1]].Omega, point.Omega);
  }
  return sweep;
}

StabilityChart stability_chart(const RotorParams& rotor, const ControllerGains& gains, std::vector<double> Omega,
                               std::vector<double> P2, int threads) {
  for (double value : Omega) check_Omega(value);
  StabilityChart chart{std::move(Omega), std::move(P2), {}};
  const std::size_t columns = chart.Omega.size();
  const std::size_t cells = columns * chart.P2.size();
  chart.max_abs.assign(cells, 0.0);

  // Cells are interleaved over workers; each is computed alone, so the chart is the same for any count.
  const auto work = [&](std::size_t first, std::size_t stride) {
    for (std::size_t cell = first; cell < cells; cell += stride) {
      const ControllerGains cell_gains = modulated(gains, chart.P2[cell / columns]);
      chart.max_abs[cell] = mathieu_check(rotor, cell_gains, chart.Omega[cell % columns]).max_abs;
    }
  };
  // parallel_for runs every stride on the workers it could make (a system that refuses a thread leaves fewer).
  const int workers = std::clamp(threads, 1, 64);
  parallel_for(workers, workers, [&](int w) { work(static_cast<std::size_t>(w), static_cast<std::size_t>(workers)); });
  return chart;
}

std::optional<double> critical_P2(const RotorParams& rotor, const ControllerGains& gains, double Omega, double P2_max,
                                  double tolerance) {
  const auto stable_at = [&](double P2) { return mathieu_check(rotor, modulated(gains, P2), Omega).stable; };
  if (!stable_at(0.0)) return 0.0;
  constexpr int scan = 64;
  double stable_P2 = 0.0;
  for (int k = 1; k <= scan; ++k) {
    double unstable_P2 = P2_max * k / scan;
    if (stable_at(unstable_P2)) {
      stable_P2 = unstable_P2;
      continue;
    }
    for (int halving = 0; keep_halving(stable_P2, unstable_P2, tolerance, halving); ++halving) {
      const double middle = 0.5 * (stable_P2 + unstable_P2);
      (stable_at(middle) ? stable_P2 : unstable_P2) = middle;
    }
    return 0.5 * (stable_P2 + unstable_P2);
  }
  return std::nullopt;
}

}  // namespace whirl
