#include "analysis/sensitivity.hpp"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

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

// Maximise f over [0, hi]: a uniform scan, then golden-section search in the best point's bracket.
SensitivityPeak maximise(const std::function<double(double)>& f, double hi) {
  constexpr int scan = 512;
  const double h = hi / scan;
  int best = 0;
  double best_value = -1.0;
  for (int i = 0; i <= scan; ++i) {
    const double v = f(i * h);
    if (v > best_value) best_value = v, best = i;
  }
  double a = std::max(0.0, (best - 1) * h), b = std::min(hi, (best + 1) * h);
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
  return {best_value, best * h};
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
  const double half_P2 = gains.kind == ControllerKind::tvs ? gains.P2 / 2.0 : 0.0;
  Eigen::MatrixXcd M = Eigen::MatrixXcd::Identity(n, n);  // I + G C
  for (int row = 0; row < n; ++row) {
    const double w = omega + (row - harmonics) * Omega;
    const Complex g = plant(rotor, w);
    M(row, row) += g * Complex(P1, gains.d * w);
    if (row > 0) M(row, row - 1) += g * half_P2;
    if (row + 1 < n) M(row, row + 1) += g * half_P2;
  }
  // ‖(I + GC)⁻¹‖₂ = 1 / σ_min(I + GC).
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(M);
  const double smallest = svd.singularValues()(n - 1);
  return smallest > 0.0 ? 1.0 / smallest : std::numeric_limits<double>::infinity();
}

SensitivityPeak sensitivity_peak(const RotorParams& rotor, double Kp, double d) {
  return maximise([&](double w) { return std::abs(sensitivity(rotor, Kp, d, w)); }, scan_limit(rotor, Kp));
}

SensitivityPeak harmonic_sensitivity_peak(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                          int harmonics) {
  const double Kp_max = gains.mean_gain() + (gains.kind == ControllerKind::tvs ? std::fabs(gains.P2) : 0.0);
  return maximise([&](double w) { return harmonic_sensitivity_gain(rotor, gains, Omega, w, harmonics); },
                  scan_limit(rotor, Kp_max));
}

char zone_of(double value, const std::array<double, 3>& limits) {
  if (!(value < limits[2])) return 'D';
  if (value >= limits[1]) return 'C';
  if (value >= limits[0]) return 'B';
  return 'A';
}

}  // namespace whirl
