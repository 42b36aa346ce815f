#include "analysis/spectrum.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace whirl {
namespace {

constexpr double pi = std::numbers::pi;

// τ_j = τ0 + j·Δτ, Δτ = 2π/(Ω·N), over `periods` forcing periods.
std::vector<double> sample(const std::function<double(double)>& f, double Omega, int per_period, int periods,
                           double tau0 = 0.7) {
  const double dtau = 2.0 * pi / (Omega * per_period);
  std::vector<double> v(static_cast<std::size_t>(per_period * periods));
  for (std::size_t j = 0; j < v.size(); ++j) v[j] = f(tau0 + static_cast<double>(j) * dtau);
  return v;
}

std::size_t bin_of(const Spectrum& s, double frequency) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < s.frequency.size(); ++i)
    if (std::abs(s.frequency[i] - frequency) < std::abs(s.frequency[best] - frequency)) best = i;
  return best;
}

double hann(std::size_t j, std::size_t n) { return 0.5 - 0.5 * std::cos(2.0 * pi * j / n); }

TEST(Spectrum, KnownTonesGiveFrequencyToTheBinAndMeanSquareToATenthDb) {
  const double Omega = 0.55;
  const int periods = 200;
  const auto x =
      sample([&](double t) { return 0.1 + 0.3 * std::cos(Omega * t + 0.4) + 0.05 * std::cos(0.4 * Omega * t + 1.1); },
             Omega, 64, periods);
  const Spectrum s = power_spectrum(x, Omega, periods);
  EXPECT_DOUBLE_EQ(s.bin_width, Omega / periods);
  EXPECT_NEAR(s.mean_x, 0.1, 1e-12);
  ASSERT_EQ(s.frequency.size(), x.size() / 2 + 1);

  const std::vector<Peak> peaks = find_peaks(s);
  ASSERT_EQ(peaks.size(), 2u);  // Hann leakage of bin-centred tones stays in the neighbours: no side peaks
  EXPECT_NEAR(peaks[0].frequency, Omega, s.bin_width / 100);
  EXPECT_NEAR(peaks[0].power_db, 10 * std::log10(0.3 * 0.3 / 2), 0.1);
  EXPECT_NEAR(peaks[1].frequency, 0.4 * Omega, s.bin_width / 100);
  EXPECT_NEAR(peaks[1].power_db, 10 * std::log10(0.05 * 0.05 / 2), 0.1);
  EXPECT_EQ(peaks[0].label, "Ω");
  EXPECT_EQ(peaks[1].label, "2Ω/5");
  // The removed mean leaves no DC line.
  EXPECT_LT(s.power_db[0], peaks[1].power_db - 100);
}

TEST(Spectrum, ParsevalHoldsForTheWindowedTransform) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int periods = 30, per_period = 50;
  const std::size_t n = periods * per_period;
  std::vector<double> x(n), y(n);
  for (std::size_t j = 0; j < n; ++j) {
    x[j] = 0.2 + noise(rng);
    y[j] = -0.1 + noise(rng);
  }
  double mx = 0, my = 0, S1 = 0;
  for (std::size_t j = 0; j < n; ++j) mx += x[j] / n, my += y[j] / n, S1 += hann(j, n);
  double energy_x = 0, energy_z = 0;  // Σ (w·(x − x̄))², Σ w²·|z − z̄|²
  for (std::size_t j = 0; j < n; ++j) {
    const double w = hann(j, n);
    energy_x += std::pow(w * (x[j] - mx), 2);
    energy_z += w * w * (std::pow(x[j] - mx, 2) + std::pow(y[j] - my, 2));
  }
  // Σ_k |X_k|² = n·Σ_j |w_j x_j|², and the spectra are |X_k|²/S1² (one-sided bins counted twice).
  double sum_x = 0, sum_z = 0;
  for (double p : power_spectrum(x, 1.3, periods).power) sum_x += p;
  for (double p : full_spectrum(x, y, 1.3, periods).power) sum_z += p;
  EXPECT_NEAR(sum_x, n * energy_x / (S1 * S1), 1e-12 * sum_x);
  EXPECT_NEAR(sum_z, n * energy_z / (S1 * S1), 1e-12 * sum_z);
}

TEST(Spectrum, HannToneSpreadsOverThreeBinsWithNoiseBandwidthOneAndAHalf) {
  const double Omega = 1.1, A = 0.7;
  const int periods = 20;
  const Spectrum s =
      power_spectrum(sample([&](double t) { return A * std::cos(3 * Omega * t); }, Omega, 16, periods), Omega, periods);
  const std::size_t k = bin_of(s, 3 * Omega);
  EXPECT_NEAR(s.power[k], A * A / 2, 1e-12);
  EXPECT_NEAR(s.power[k - 1], A * A / 8, 1e-12);  // −6.02 dB neighbours
  EXPECT_NEAR(s.power[k + 1], A * A / 8, 1e-12);
  EXPECT_NEAR(s.power[k - 1] + s.power[k] + s.power[k + 1], 1.5 * A * A / 2, 1e-12);
  EXPECT_LT(s.power[k + 2], 1e-28);
}

TEST(Spectrum, OffBinToneIsRefinedByTheParabola) {
  const double Omega = 0.8;
  const int periods = 100;
  const double f = (37.3 / periods) * Omega;  // 0.3 bin off bin 37
  const Spectrum s =
      power_spectrum(sample([&](double t) { return 0.2 * std::cos(f * t); }, Omega, 32, periods), Omega, periods);
  const std::vector<Peak> peaks = find_peaks(s);
  ASSERT_FALSE(peaks.empty());
  EXPECT_NEAR(peaks[0].frequency, f, 0.02 * s.bin_width);
  // Uncorrected the Hann scalloping at 0.3 bin would cost ≈ 0.53 dB; the parabola recovers most of it.
  EXPECT_NEAR(peaks[0].power_db, 10 * std::log10(0.02), 0.15);
}

TEST(Spectrum, FullSpectrumOfForwardCircleHasNoBackwardComponent) {
  const double Omega = 0.9, r = 0.35, w = 0.6 * Omega;
  const int periods = 50;
  const auto x = sample([&](double t) { return r * std::cos(w * t); }, Omega, 40, periods);
  const auto y = sample([&](double t) { return r * std::sin(w * t); }, Omega, 40, periods);
  const Spectrum forward = full_spectrum(x, y, Omega, periods);
  EXPECT_TRUE(forward.full);
  EXPECT_NEAR(forward.power_db[bin_of(forward, w)], 10 * std::log10(r * r), 1e-9);
  EXPECT_LT(forward.power_db[bin_of(forward, -w)], forward.power_db[bin_of(forward, w)] - 100);
  const std::vector<Peak> peaks = find_peaks(forward);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0].label, "3Ω/5");

  // Reversing y reverses the whirl: the same circle run clockwise sits at −ω only.
  std::vector<double> minus_y(y.size());
  for (std::size_t j = 0; j < y.size(); ++j) minus_y[j] = -y[j];
  const Spectrum backward = full_spectrum(x, minus_y, Omega, periods);
  EXPECT_NEAR(backward.power_db[bin_of(backward, -w)], 10 * std::log10(r * r), 1e-9);
  EXPECT_LT(backward.power_db[bin_of(backward, w)], backward.power_db[bin_of(backward, -w)] - 100);
  ASSERT_EQ(find_peaks(backward).size(), 1u);
  EXPECT_EQ(find_peaks(backward)[0].label, "-3Ω/5");
}

TEST(Spectrum, FullSpectrumBinsRunFromNegativeToPositiveFrequency) {
  const int periods = 3;
  const std::vector<double> even(12, 0.0), odd(15, 0.0);
  const Spectrum a = full_spectrum(even, even, 2.0, periods);
  ASSERT_EQ(a.frequency.size(), 12u);
  EXPECT_DOUBLE_EQ(a.frequency.front(), -5 * 2.0 / periods);
  EXPECT_DOUBLE_EQ(a.frequency.back(), 6 * 2.0 / periods);
  const Spectrum b = full_spectrum(odd, odd, 2.0, periods);
  ASSERT_EQ(b.frequency.size(), 15u);
  EXPECT_DOUBLE_EQ(b.frequency.front(), -7 * 2.0 / periods);
  EXPECT_DOUBLE_EQ(b.frequency.back(), 7 * 2.0 / periods);
  EXPECT_EQ(a.power_db[0], min_power_db);
}

TEST(Spectrum, LabelsNameSubharmonicsAsRationalMultiplesOfOmega) {
  const double Omega = 0.55;
  const int periods = 200;
  // On bins, but with no n·Ω/m (m ≤ 16) within half a bin: 0.531 and a natural frequency 0.8525.
  const double odd = 193.0 / periods * Omega, natural = 310.0 / periods * Omega;
  const auto x = sample(
      [&](double t) {
        return 0.3 * std::cos(Omega * t / 5) + 0.2 * std::cos(2 * Omega * t / 5) + 0.1 * std::cos(Omega * t) +
               0.05 * std::cos(1.5 * Omega * t) + 0.02 * std::cos(odd * t) + 0.01 * std::cos(natural * t);
      },
      Omega, 50, periods);
  PeakOptions options;
  options.natural_frequency = natural;
  const std::vector<Peak> peaks = find_peaks(power_spectrum(x, Omega, periods), options);
  ASSERT_EQ(peaks.size(), 6u);
  EXPECT_EQ(peaks[0].label, "Ω/5");
  EXPECT_EQ(peaks[1].label, "2Ω/5");
  EXPECT_EQ(peaks[2].label, "Ω");
  EXPECT_EQ(peaks[3].label, "3Ω/2");
  EXPECT_EQ(peaks[4].label, "0.531");
  EXPECT_EQ(peaks[5].label, "ω0");
  EXPECT_EQ(frequency_label(2 * Omega, Omega, 1e-6), "2Ω");
  EXPECT_EQ(frequency_label(8 * Omega, Omega, 1e-6), "8Ω");
  EXPECT_EQ(frequency_label(9 * Omega, Omega, 1e-6), "4.950");  // beyond 8Ω: a number, not a multiple
}

TEST(Spectrum, PeakListHonoursTheFloorAndTheCount) {
  const double Omega = 1.0;
  const int periods = 40;
  const auto x = sample(
      [&](double t) { return std::cos(Omega * t) + 1e-2 * std::cos(2 * Omega * t) + 1e-4 * std::cos(3 * Omega * t); },
      Omega, 32, periods);
  const Spectrum s = power_spectrum(x, Omega, periods);
  EXPECT_EQ(find_peaks(s).size(), 2u);  // 2Ω is 40 dB down, 3Ω 80 dB: below the default 60 dB floor
  PeakOptions wide, tight;
  wide.floor_db = 100;
  tight.floor_db = 30;
  EXPECT_EQ(find_peaks(s, wide).size(), 3u);
  EXPECT_EQ(find_peaks(s, tight).size(), 1u);
  PeakOptions one;
  one.max_peaks = 1;
  ASSERT_EQ(find_peaks(s, one).size(), 1u);
  EXPECT_EQ(find_peaks(s, one)[0].label, "Ω");
}

// docs/numerics.md ("Spectra"): a detail speed is read by its lines less than 20 dB below the strongest; a line
// exactly 20 dB below is not one of them.
TEST(Spectrum, StrongLinesAreThoseLessThanTwentyDbBelowTheStrongest) {
  EXPECT_EQ(strong_line_db, 20.0);
  const std::vector<Peak> peaks = {{0.5, -10.0, "Ω"},
                                   {0.1, -25.0, "Ω/5"},
                                   {0.2, std::nextafter(-30.0, 0.0), "2Ω/5"},  // just inside
                                   {0.3, -30.0, "3Ω/5"},                       // exactly 20 dB below: out
                                   {0.4, std::nextafter(-30.0, -1e300), "4Ω/5"}};
  std::vector<std::string> labels;
  for (const Peak& p : strong_lines(peaks)) labels.push_back(p.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"Ω", "Ω/5", "2Ω/5"}));
  EXPECT_EQ(strong_lines({{0.5, -10.0, "Ω"}}).size(), 1u);  // the strongest is always one
}

TEST(Spectrum, PlanCacheSharedAcrossThreadsGivesBitwiseIdenticalSpectra) {
  // A size no other test uses, so both threads race to create its plans.
  const double Omega = 0.47;
  const int periods = 77, per_period = 48;
  const auto x = sample([&](double t) { return 0.3 * std::cos(Omega * t) + 0.1 * std::sin(0.52 * t); }, Omega,
                        per_period, periods);
  const auto y =
      sample([&](double t) { return 0.3 * std::sin(Omega * t) - 0.2 * std::cos(1.7 * t); }, Omega, per_period, periods);
  Spectrum one[2], full[2];
  {
    std::jthread a([&] {
      one[0] = power_spectrum(x, Omega, periods);
      full[0] = full_spectrum(x, y, Omega, periods);
    });
    std::jthread b([&] {
      full[1] = full_spectrum(x, y, Omega, periods);
      one[1] = power_spectrum(x, Omega, periods);
    });
  }
  const Spectrum one_main = power_spectrum(x, Omega, periods);
  const Spectrum full_main = full_spectrum(x, y, Omega, periods);
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(one[t].power, one_main.power);  // operator== on doubles: bitwise for finite values
    EXPECT_EQ(full[t].power, full_main.power);
    EXPECT_EQ(one[t].frequency, one_main.frequency);
  }
}

TEST(Spectrum, AcceptsEigenVectorsLikeStdVectors) {
  const auto x = sample([](double t) { return std::cos(2 * t); }, 2.0, 8, 5);
  const Eigen::VectorXd ex = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  EXPECT_EQ(power_spectrum(ex, 2.0, 5).power, power_spectrum(x, 2.0, 5).power);
  EXPECT_EQ(full_spectrum(ex, ex, 2.0, 5).power, full_spectrum(x, x, 2.0, 5).power);
}

// The study validates what reaches a spectrum; a caller that breaks the contract is a bug, and aborts.
TEST(SpectrumDeathTest, ASeriesOfPartPeriodsOrNoSpeedIsABrokenInvariant) {
  const std::vector<double> x(101, 0.0);
  EXPECT_DEATH(power_spectrum(x, 1.0, 10), "internal error .*a whole number per forcing period \\(got 101 over 10");
  EXPECT_DEATH(power_spectrum(x, 0.0, 1), "internal error .*Omega must be > 0");
  EXPECT_DEATH(full_spectrum(x, std::vector<double>(100, 0.0), 1.0, 1), "internal error .*x and y differ in length");
}

}  // namespace
}  // namespace whirl
