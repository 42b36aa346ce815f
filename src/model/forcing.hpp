// The forcing's phase Ωτ, shared by the imbalance (cos, sin) and the TVS gain (cos), as a point in time that
// carries its cosine and sine. An integrator step asks for all its stage times at once (stage_phases): each
// stage rotated from the step's start by its offset Ω c h — an angle of at most a quarter turn, whose sine
// and cosine a short series gives to rounding without any range reduction. The start is the library's
// sincos, taken once per step. Results agree with a per-stage std::sin/std::cos to a few ulps.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

#include <Eigen/Core>

namespace whirl {

struct ForcingPhase {
  double tau;  // the time
  double cos;  // cos Ωτ
  double sin;  // sin Ωτ
};

inline double tau_of(const ForcingPhase& phase) { return phase.tau; }

// cos Ωτ and sin Ωτ by the library, for a single time.
inline ForcingPhase forcing_phase(double Omega, double tau) {
  const double angle = Omega * tau;
  return {tau, std::cos(angle), std::sin(angle)};
}

// sin x and cos x for |x| ≤ π/2 by their Taylor series, `terms` terms each (sin to x^(2·terms+1), cos to
// x^(2·terms)), Horner in x². series_terms(|x|) terms keep the truncation below 2^-55 relative, so the
// result is within about one ulp of the correctly rounded value; a step's stages share one count.
inline constexpr int max_series_terms = 11;
// Largest |x| for which m terms suffice: (2^-55 (2m + 2)!)^(1/(2m + 2)), rounded down.
inline constexpr double series_limits[max_series_terms] = {1.606e-4, 5.209e-3, 3.207e-2, 0.1000, 0.2206, 0.3970,
                                                           0.6276,   0.9084,   1.2344,   1.6005, 2.0021};
inline int series_terms(double abs_x) {
  int m = 1;
  while (m < max_series_terms && !(abs_x <= series_limits[m - 1])) ++m;
  return m;
}

// 1/(2j+1)! and 1/(2j)! for j = 11 … 1, highest first.
inline constexpr double small_angle_sin_terms[max_series_terms] = {
    3.868170170630684e-23, 1.9572941063391263e-20, 8.22063524662433e-18,  2.8114572543455206e-15,
    7.647163731819816e-13, 1.6059043836821613e-10, 2.505210838544172e-08, 2.7557319223985893e-06,
    0.0001984126984126984, 0.008333333333333333,   0.16666666666666666};
inline constexpr double small_angle_cos_terms[max_series_terms] = {8.896791392450574e-22,
                                                                   4.110317623312165e-19,
                                                                   1.5619206968586225e-16,
                                                                   4.779477332387385e-14,
                                                                   1.1470745597729725e-11,
                                                                   2.08767569878681e-09,
                                                                   2.755731922398589e-07,
                                                                   2.48015873015873e-05,
                                                                   0.001388888888888889,
                                                                   0.041666666666666664,
                                                                   0.5};

// The series for N angles (a step's stages), two angles at a time in one SIMD register pair: one angle at
// a time leaves the adds waiting on each other, and all angles term by term spilled them to the stack.
// Every angle sees the same operations in the same order, whichever lane it is in.
template <std::size_t N>
void small_angle_sincos(const std::array<double, N>& x, int terms, std::array<double, N>& sin_x,
                        std::array<double, N>& cos_x) {
  const int first = max_series_terms - terms;
  for (std::size_t i = 0; i < N; i += 2) {
    const bool pair = i + 1 < N;
    const Eigen::Array2d xi(x[i], pair ? x[i + 1] : 0.0);
    const Eigen::Array2d z = -xi * xi;
    Eigen::Array2d s = Eigen::Array2d::Constant(small_angle_sin_terms[first]);
    Eigen::Array2d c = Eigen::Array2d::Constant(small_angle_cos_terms[first]);
    for (int j = first + 1; j < max_series_terms; ++j) {
      s = s * z + small_angle_sin_terms[j];
      c = c * z + small_angle_cos_terms[j];
    }
    const Eigen::Array2d sine = xi + xi * (z * s), cosine = 1.0 + z * c;
    sin_x[i] = sine[0];
    cos_x[i] = cosine[0];
    if (pair) {
      sin_x[i + 1] = sine[1];
      cos_x[i + 1] = cosine[1];
    }
  }
}

inline void small_angle_sincos(double x, int terms, double& sin_x, double& cos_x) {
  std::array<double, 1> s, c;
  small_angle_sincos(std::array<double, 1>{x}, terms, s, c);
  sin_x = s[0];
  cos_x = c[0];
}

// Largest |Ω h| (Ω times a step) for which stage_phases rotates rather than calls the library per stage.
inline constexpr double max_rotated_angle = std::numbers::pi / 2.0;

// The phases at t0 + c_i h for the nodes c_i ∈ [0, 1] of a Runge–Kutta step from the phase at t0, the
// series over all nodes at once.
template <std::size_t N>
std::array<ForcingPhase, N> stage_phases(double Omega, const ForcingPhase& start, double h,
                                         const std::array<double, N>& nodes) {
  std::array<ForcingPhase, N> phases;
  const double t0 = start.tau;
  if (!(std::abs(Omega * h) <= max_rotated_angle)) {
    for (std::size_t i = 0; i < N; ++i) phases[i] = forcing_phase(Omega, t0 + nodes[i] * h);
    return phases;
  }
  std::array<double, N> x, sin_x, cos_x;
  for (std::size_t i = 0; i < N; ++i) x[i] = Omega * (nodes[i] * h);
  small_angle_sincos(x, series_terms(std::abs(Omega * h)), sin_x, cos_x);  // the nodes lie in [0, 1]
  for (std::size_t i = 0; i < N; ++i)
    phases[i] = {t0 + nodes[i] * h, start.cos * cos_x[i] - start.sin * sin_x[i],
                 start.sin * cos_x[i] + start.cos * sin_x[i]};
  return phases;
}

}  // namespace whirl
