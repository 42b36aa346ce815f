// Floquet stability of the contact-free system linearised about the bearing centre (docs/model.md,
// docs/calibration.md): the paper chose the TVS gains so that this Mathieu-type system is stable. With Kp(τ) = P1 + P2
// cos Ωτ (PD: Kp = p) the linearisation is x'' + d x' + (Kp(τ) − 1 − α/2) x = 0 and the same in y; the 4×4 monodromy is
// computed in full anyway, so a coupling term added to the model later is not silently dropped.
//
// Accuracy: the fundamental matrix is integrated with the 4-stage Gauss–Legendre method (order 8), with
// steps chosen so that |ν·h| ≤ 0.4 for the fastest rate ν of the system (30–300 steps per period over
// Ω ∈ [0.1, 2]): multipliers agree with the exact ones (PD) to ~1e-13 and the TVS monodromy with twice as
// many steps to < 1e-12 (measured in tests/analysis/mathieu_test.cpp). A 200 × 120 stability chart takes
// ≈ 1.8 s on one core.
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "model/params.hpp"

namespace whirl {

// A(τ) of the linearisation s' = A(τ)·s about the centre, s = (x, y, x', y'), derived from the magnet forces
// of docs/model.md (imbalance and gravity are forcing, not part of the homogeneous system; contact is
// inactive at the centre).
Eigen::Matrix4d linearised_matrix(const RotorParams& rotor, const ControllerGains& gains, double Omega, double tau);

// The step count monodromy_matrix uses by default: |ν·h| ≤ 0.4 for ν = Ω + √(max|Kp| + 1 + |α|) + |d|.
int monodromy_steps(const RotorParams& rotor, const ControllerGains& gains, double Omega);

// Φ(T) for Φ' = A(τ)Φ, Φ(0) = I, T = 2π/Ω, by `steps` Gauss–Legendre steps (0: monodromy_steps).
Eigen::Matrix4d monodromy_matrix(const RotorParams& rotor, const ControllerGains& gains, double Omega, int steps = 0);

struct MathieuResult {  // filled by mathieu_check, one forcing speed
  double Omega = 0.0;
  Eigen::Matrix4d monodromy;                        // Φ(2π/Ω)
  std::array<std::complex<double>, 4> multipliers;  // eigenvalues of the monodromy, largest modulus first
  double max_abs = 0.0;                             // |multipliers[0]|
  bool stable = false;                              // max_abs < 1 (undamped, d = 0: marginal, decided by roundoff)
};

// Omega > 0 and finite (asserted: WHIRL_ASSERT).
MathieuResult mathieu_check(const RotorParams& rotor, const ControllerGains& gains, double Omega);

struct OmegaRange {
  double lo, hi;
};

struct MathieuSweep {                       // filled by mathieu_sweep; summary.json's "mathieu"
  std::vector<MathieuResult> points;        // one per requested Ω, in the order given
  std::vector<OmegaRange> unstable_ranges;  // merged, ascending; ends refined by bisection between
                                            // grid neighbours (an end at the grid's edge stays there)
  bool stable = true;                       // no point unstable
  double max_multiplier = 0.0;              // largest max_abs over the points
  double Omega_at_max = 0.0;                // where it occurs
};

// Ω values need not be sorted; unstable_ranges are built on their ascending order.
MathieuSweep mathieu_sweep(const RotorParams& rotor, const ControllerGains& gains, const std::vector<double>& Omegas);

struct StabilityChart {         // filled by stability_chart, shaded by the figure layer
  std::vector<double> Omega;    // column axis
  std::vector<double> P2;       // row axis
  std::vector<double> max_abs;  // row-major: max_abs[row·Omega.size() + col] at (P2[row], Omega[col])
  double at(std::size_t row, std::size_t col) const { return max_abs[row * Omega.size() + col]; }
};

// max |multiplier| over an Ω × P2 grid with Kp = P1 + P2 cos Ωτ, P1 = gains.mean_gain() (so a PD study
// charts the modulation of its own p), d and α from the study. Each cell is independent, so any thread
// count gives bitwise the same chart.
StabilityChart stability_chart(const RotorParams& rotor, const ControllerGains& gains, std::vector<double> Omega,
                               std::vector<double> P2, int threads = 1);

// The smallest P2 ≥ 0 at which the system turns unstable at this Ω (TVS with P1 = gains.mean_gain()):
// the first unstable point of a 64-step scan of [0, P2_max], refined by bisection to `tolerance`.
// 0 if already unstable unmodulated; nullopt if stable all the way to P2_max.
std::optional<double> critical_P2(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                  double P2_max = 1.0, double tolerance = 1e-10);

}  // namespace whirl
