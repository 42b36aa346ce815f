#include "analysis/sensitivity.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace whirl {

namespace {

using Complex = std::complex<double>;

// The magnets' negative stiffness with the coupling's share, docs/model.md: x'' = (1 + α/2) x + i + ….
double negative_stiffness(const RotorParams& rotor) { return 1.0 + rotor.alpha / 2.0; }

Complex plant(const RotorParams& rotor, double omega) {
  return 1.0 / Complex(-omega * omega - negative_stiffness(rotor), 0.0);
}

// Past the largest natural frequency √(Kp − k) the loop's |S| falls to 1: scan to a few times it.
double scan_limit(const RotorParams& rotor, double Kp_max) {
  return 4.0 * std::sqrt(std::max(Kp_max - negative_stiffness(rotor), 0.0) + 1.0);
}

// Maximise f over [0, hi]: a uniform scan of `scan` intervals plus the given extra points, then a golden-section
// search in the bracket of the best point.
SensitivityPeak maximise(const std::function<double(double)>& f, double hi, int scan,
                         const std::vector<double>& extra = {}) {
  std::vector<double> at;
  for (int i = 0; i <= scan; ++i) at.push_back(hi * i / scan);
  for (double w : extra)
    if (w > 0.0 && w < hi) at.push_back(w);
  std::sort(at.begin(), at.end());
  std::size_t best = 0;
  double best_value = -1.0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double v = f(at[i]);
    if (v > best_value) best_value = v, best = i;
  }
  double a = at[best > 0 ? best - 1 : 0], b = at[std::min(best + 1, at.size() - 1)];
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 80 && b - a > 1e-13 * std::max(1.0, b); ++it) {
    if (fc > fd) {
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
  }
  const double mid = 0.5 * (a + b), fm = f(mid);
  if (fm >= best_value) return {fm, mid};
  return {best_value, at[best]};
}

}  // namespace

Complex sensitivity(const RotorParams& rotor, double Kp, double d, double omega) {
  const Complex control(Kp, d * omega);
  return 1.0 / (1.0 + plant(rotor, omega) * control);
}

double harmonic_sensitivity_gain(const RotorParams& rotor, const ControllerGains& gains, double Omega, double omega,
                                 int harmonics) {
  const int n = 2 * harmonics + 1;
  const double P1 = gains.mean_gain();
  const double half_P2 = modulation_amplitude(gains) / 2.0;
  Eigen::MatrixXcd M = Eigen::MatrixXcd::Identity(n, n);  // I + G C
  for (int row = 0; row < n; ++row) {
    const double w = omega + (row - harmonics) * Omega;
    const Complex g = plant(rotor, w);
    M(row, row) += g * Complex(P1, gains.d * w);
    if (row > 0) M(row, row - 1) += g * half_P2;
    if (row + 1 < n) M(row, row + 1) += g * half_P2;
  }
  // ‖(I + GC)⁻¹‖₂ = 1 / σ_min(I + GC), σ_min² the smallest eigenvalue of the Hermitian (I + GC)ᴴ(I + GC): an
  // eigenvalue solver, a tenth of a complex SVD's cost; its error, ε λ_max / λ_min relative, stays below 1e-10 for
  // any gain the zones can tell apart.
  const Eigen::MatrixXcd H = M.adjoint() * M;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> eigen(H, Eigen::EigenvaluesOnly);
  const double smallest = eigen.eigenvalues()(0);
  return smallest > 0.0 ? 1.0 / std::sqrt(smallest) : std::numeric_limits<double>::infinity();
}

SensitivityPeak sensitivity_peak(const RotorParams& rotor, double Kp, double d) {
  return maximise([&](double w) { return std::abs(sensitivity(rotor, Kp, d, w)); }, scan_limit(rotor, Kp), 512);
}

SensitivityPeak harmonic_sensitivity_peak(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                          int harmonics) {
  const double Kp_max = gains.mean_gain() + std::fabs(modulation_amplitude(gains));
  const double hi = scan_limit(rotor, Kp_max);
  // The lifted gain peaks where a harmonic ω + nΩ meets a resonance of the mean-gain loop: scan coarsely, and at
  // those frequencies too, so that a narrow peak between scan points is not missed.
  const double resonance = sensitivity_peak(rotor, gains.mean_gain(), gains.d).omega;
  std::vector<double> extra;
  for (int n = -harmonics; n <= harmonics; ++n) extra.push_back(std::fabs(resonance + n * Omega));
  return maximise([&](double w) { return harmonic_sensitivity_gain(rotor, gains, Omega, w, harmonics); }, hi, 128,
                  extra);
}

char zone_of(double value, const std::array<double, 3>& limits) {
  if (!(value < limits[2])) return 'D';
  if (value >= limits[1]) return 'C';
  if (value >= limits[0]) return 'B';
  return 'A';
}

}  // namespace whirl
