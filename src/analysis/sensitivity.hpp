// The sensitivity function of the linearised bearing loop (ISO 14839-3): S(jω) = 1/(1 + G(jω) C(jω)), with the
// plant G(s) = 1/(s² − k) of docs/model.md's linearisation about the centre (k = 1 + α/2: the magnets' negative
// stiffness 1 and the coupling's α/2; the current gain is 1 in these units) and the control law C(s) = Kp + d s
// (i = −C x). Frequencies are in units of ω_n, as Ω is.
//
// For TVS, Kp(τ) = P1 + P2 cos Ωτ makes the loop periodic. Its mean-gain sensitivity is the PD one with Kp = P1;
// its harmonic (lifted, Floquet–Fourier) sensitivity is the harmonic transfer operator (I + G C)⁻¹ acting on the
// harmonics ω + nΩ, n = −N … N: G is diagonal, G_nn = G(j(ω + nΩ)), and C is tridiagonal, C_nn = P1 + j d (ω + nΩ)
// and C_n,n±1 = P2/2 (the cos Ωτ shifts a harmonic by ±Ω). Its gain at ω is the largest singular value, the
// worst amplification from any disturbance in those harmonics to the loop's error; as P2 → 0 it is
// max_n |S(j(ω + nΩ))|, whose peak over ω is the mean-gain peak.
#pragma once

#include <array>
#include <complex>

#include "model/params.hpp"

namespace whirl {

// S(jω) of the time-invariant loop with proportional gain Kp and derivative gain d.
std::complex<double> sensitivity(const RotorParams& rotor, double Kp, double d, double omega);

// The largest singular value of the lifted sensitivity at ω of a TVS loop at rotor speed Omega, truncated at
// ±harmonics. For a PD controller (or P2 = 0) the matrix is diagonal.
double harmonic_sensitivity_gain(const RotorParams& rotor, const ControllerGains& gains, double Omega, double omega,
                                 int harmonics);

struct SensitivityPeak {
  double peak = 0.0;   // max over ω ≥ 0 of |S| (or of the lifted gain)
  double omega = 0.0;  // where, in units of ω_n
};

// The peak of |S(jω)| over ω ≥ 0 for gain Kp (a scan, then a golden-section refinement of the best bracket).
SensitivityPeak sensitivity_peak(const RotorParams& rotor, double Kp, double d);
// The peak of the lifted gain over ω in [0, ω_max] at rotor speed Omega (the same scan and refinement).
SensitivityPeak harmonic_sensitivity_peak(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                          int harmonics);

// ISO 14839-3 / -2 zone of a value against increasing limits [A/B, B/C, C/D]: 'A' below the first, … 'D' at or
// above the last.
char zone_of(double value, const std::array<double, 3>& limits);

}  // namespace whirl
