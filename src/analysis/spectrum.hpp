// Power spectra of a rotor's response (docs/numerics.md): one-sided spectra of x or y, and the full spectrum of
// z = x + i·y that separates forward whirl (ω > 0) from backward whirl (ω < 0), plus labelled peaks.
//
// Input: samples at τ_j = τ0 + j·Δτ over an integer number of forcing periods, Δτ = 2π/(Ω·N), N samples
// per period, M = N·periods samples. In τ = ω_n t an angular frequency is the ratio ω/ω_n, so bin k sits at
// k·Ω/periods: every harmonic and every subharmonic Ω·n/m with m dividing `periods` falls on a bin.
//
// Normalisation (both spectra): mean removed, periodic Hann window w_j = ½(1 − cos 2πj/M), power corrected
// for the window's coherent gain Σw/M = ½, so a bin-centred tone reads its mean square:
//   one-sided:  A·cos(ωτ + φ)            → power A²/2 at +ω, i.e. 10·log10(A²/2) dB;
//   full:       r·(cos ωτ, sin ωτ) circle → power r²   at +ω, i.e. 10·log10(r²)   dB (and nothing at −ω).
// A tone between bins reads up to 1.42 dB low (Hann scalloping) before parabolic peak refinement; the
// window spreads a tone over three bins, so summed bin powers are 1.5× the tone's (Hann's noise bandwidth).
//
// Thread safety: FFTW plans are made once per (size, kind), under a lock, and executed with the new-array
// functions on per-thread buffers, so these functions may be called from any number of threads.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace whirl {

struct Spectrum {                 // filled by power_spectrum / full_spectrum
  std::vector<double> frequency;  // ω/ω_n of each bin, ascending: k·Ω/periods (full: negative k first)
  std::vector<double> power;      // mean-square power per bin (normalisation above), ≥ 0
  std::vector<double> power_db;   // 10·log10(power), floored at min_power_db
  double bin_width = 0.0;         // Ω/periods
  double Omega = 0.0;             // forcing speed ratio the series was sampled against
  int periods = 0;                // forcing periods in the series
  double mean_x = 0.0;            // removed before the transform (x, or the signal for one-sided)
  double mean_y = 0.0;            // removed before the transform (full spectrum only)
  bool full = false;              // true: spectrum of x + i·y over negative and positive frequencies
};

// Powers of exactly zero (or below 1e-30) show as this, so a figure's autoscale is never −∞.
inline constexpr double min_power_db = -300.0;

// One-sided spectrum of a real signal (x or y): bins k = 0 … ⌊M/2⌋. Asserts (WHIRL_ASSERT) Omega > 0,
// periods ≥ 1, the size a positive multiple of periods and at least 4 samples.
Spectrum power_spectrum(std::span<const double> signal, double Omega, int periods);
Spectrum power_spectrum(const Eigen::Ref<const Eigen::VectorXd>& signal, double Omega, int periods);

// Full spectrum of z = x + i·y: bins k = −⌈M/2⌉+1 … ⌊M/2⌋, forward whirl at positive frequencies.
Spectrum full_spectrum(std::span<const double> x, std::span<const double> y, double Omega, int periods);
Spectrum full_spectrum(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y,
                       double Omega, int periods);

struct Peak {         // filled by find_peaks
  double frequency;   // ω/ω_n, refined between bins by a parabola through the dB values
  double power_db;    // refined peak power
  std::string label;  // "Ω", "2Ω", "Ω/5", "3Ω/2", "-Ω" (backward), "ω0", or the ratio "0.532"
};

struct PeakOptions {
  int max_peaks = 12;                       // the strongest this many, reported in descending power
  double floor_db = 60.0;                   // ignore maxima more than this below the largest
  int max_denominator = 16;                 // label n·Ω/m for m ≤ this …
  int max_numerator_per_den = 8;            // … and n ≤ this·m (up to 8Ω)
  std::optional<double> natural_frequency;  // contact-free √(k), labelled "ω0" when no multiple of Ω matches
};

// The dominant local maxima of a spectrum (DC excluded), strongest first.
std::vector<Peak> find_peaks(const Spectrum& spectrum, const PeakOptions& options = {});

// The spectral lines a detail speed is read by (docs/numerics.md, "Spectra"): of `peaks`, strongest first as
// find_peaks gives them, those less than strong_line_db below the strongest; a line exactly strong_line_db
// below it is not one.
inline constexpr double strong_line_db = 20.0;
std::vector<Peak> strong_lines(const std::vector<Peak>& peaks);

// The label of a frequency: the rational multiple n·Ω/m with the smallest m (then smallest n) within
// `tolerance` of |frequency|, else "ω0" if within tolerance of the natural frequency, else the number with
// three decimals. Negative frequencies (backward whirl) get a leading '-'.
std::string frequency_label(double frequency, double Omega, double tolerance, const PeakOptions& options = {});

}  // namespace whirl
