#include "analysis/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <fftw3.h>

#include "base/check.hpp"
#include "base/number_text.hpp"

namespace whirl {
namespace {

enum class PlanKind { real_to_complex, complex_forward };

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};

// Plans live for the process. FFTW's planner is not thread-safe, so every plan is made under one lock;
// FFTW_ESTIMATE keeps the chosen algorithm (and so every bit of the result) independent of timing.
class PlanCache {
 public:
  PlanCache() = default;
  PlanCache(const PlanCache&) = delete;
  PlanCache& operator=(const PlanCache&) = delete;
  ~PlanCache() {
    for (auto& entry : plans_) fftw_destroy_plan(entry.second);
  }

  fftw_plan get(PlanKind kind, int n) {
    std::lock_guard lock(mutex_);
    const auto key = std::make_pair(kind, n);
    if (auto found = plans_.find(key); found != plans_.end()) return found->second;
    fftw_plan plan = make(kind, n);
    if (plan == nullptr) throw std::runtime_error("FFTW could not plan a transform of size " + std::to_string(n));
    plans_.emplace(key, plan);
    return plan;
  }

 private:
  // Planning buffers come from fftw_malloc, like the per-thread execution buffers, so both share the
  // SIMD alignment the plan may assume.
  static fftw_plan make(PlanKind kind, int n) {
    const std::unique_ptr<fftw_complex, FftwFree> out(fftw_alloc_complex(static_cast<std::size_t>(n)));
    if (kind == PlanKind::real_to_complex) {
      const std::unique_ptr<double, FftwFree> in(fftw_alloc_real(static_cast<std::size_t>(n)));
      return fftw_plan_dft_r2c_1d(n, in.get(), out.get(), FFTW_ESTIMATE);
    }
    const std::unique_ptr<fftw_complex, FftwFree> in(fftw_alloc_complex(static_cast<std::size_t>(n)));
    return fftw_plan_dft_1d(n, in.get(), out.get(), FFTW_FORWARD, FFTW_ESTIMATE);
  }

  std::mutex mutex_;
  std::map<std::pair<PlanKind, int>, fftw_plan> plans_;
};

PlanCache& plan_cache() {
  static PlanCache cache;
  return cache;
}

// A growable fftw_malloc'd array; one per thread and role, so executing a shared plan needs no lock.
template <class T>
class AlignedBuffer {
 public:
  T* get(std::size_t n) {
    if (n > capacity_) {
      data_.reset(static_cast<T*>(fftw_malloc(sizeof(T) * n)));
      if (!data_) throw std::bad_alloc();
      capacity_ = n;
    }
    return data_.get();
  }

 private:
  std::unique_ptr<T, FftwFree> data_;
  std::size_t capacity_ = 0;
};

struct ThreadBuffers {
  AlignedBuffer<double> real_in;
  AlignedBuffer<fftw_complex> complex_in;
  AlignedBuffer<fftw_complex> complex_out;
};

ThreadBuffers& thread_buffers() {
  thread_local ThreadBuffers buffers;
  return buffers;
}

void check_sampling(std::size_t size, double Omega, int periods) {
  // The study validates the speeds, periods and samples per period that reach here (exit 2 before any run).
  WHIRL_ASSERT(Omega > 0.0 && std::isfinite(Omega), "spectrum: Omega must be > 0 and finite");
  WHIRL_ASSERT(periods >= 1, "spectrum: periods must be >= 1");
  WHIRL_ASSERT(size >= 4 && size % static_cast<std::size_t>(periods) == 0,
               "spectrum: need >= 4 samples, a whole number per forcing period (got " + std::to_string(size) +
                   " over " + std::to_string(periods) + " periods)");
  WHIRL_ASSERT(size <= static_cast<std::size_t>(std::numeric_limits<int>::max()),
               "spectrum: series too long for FFTW's int sizes");
}

// Periodic Hann: for a series over whole periods, a bin-centred tone leaks only into its two neighbours.
double hann(std::size_t j, std::size_t n) {
  return 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n));
}

double window_sum(std::size_t n) {
  double sum = 0.0;
  for (std::size_t j = 0; j < n; ++j) sum += hann(j, n);
  return sum;
}

double mean_of(std::span<const double> v) {
  double sum = 0.0;
  for (double value : v) sum += value;
  return sum / static_cast<double>(v.size());
}

double to_db(double power) { return power < 1e-30 ? min_power_db : 10.0 * std::log10(power); }

Spectrum empty_spectrum(double Omega, int periods, bool full) {
  Spectrum spectrum;
  spectrum.Omega = Omega;
  spectrum.periods = periods;
  spectrum.bin_width = Omega / periods;
  spectrum.full = full;
  return spectrum;
}

void push_bin(Spectrum& spectrum, long k, double power) {
  spectrum.frequency.push_back(static_cast<double>(k) * spectrum.bin_width);
  spectrum.power.push_back(power);
  spectrum.power_db.push_back(to_db(power));
}

std::span<const double> as_span(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return {v.data(), static_cast<std::size_t>(v.size())};
}

// "Ω", "2Ω", "Ω/5", "3Ω/2"; built by appending (GCC 12 warns falsely on some operator+ chains).
std::string format_multiple(bool negative, long n, long m) {
  std::string label = negative ? "-" : "";
  if (n != 1) label.append(std::to_string(n));
  label.append("Ω");
  if (m != 1) label.append("/").append(std::to_string(m));
  return label;
}

}  // namespace

Spectrum power_spectrum(std::span<const double> signal, double Omega, int periods) {
  check_sampling(signal.size(), Omega, periods);
  const std::size_t n = signal.size();
  const std::size_t bins = n / 2 + 1;

  ThreadBuffers& buffers = thread_buffers();
  double* in = buffers.real_in.get(n);
  fftw_complex* out = buffers.complex_out.get(bins);

  // The mean would otherwise leak through the window into the lowest bins and hide low subharmonics.
  const double mean = mean_of(signal);
  for (std::size_t j = 0; j < n; ++j) in[j] = (signal[j] - mean) * hann(j, n);
  fftw_execute_dft_r2c(plan_cache().get(PlanKind::real_to_complex, static_cast<int>(n)), in, out);

  Spectrum spectrum = empty_spectrum(Omega, periods, false);
  spectrum.mean_x = mean;
  const double gain = window_sum(n);
  for (std::size_t k = 0; k < bins; ++k) {
    const double magnitude2 = out[k][0] * out[k][0] + out[k][1] * out[k][1];
    // Interior bins carry their mirror image at −k too; DC and Nyquist have none.
    const bool has_mirror = k != 0 && 2 * k != n;
    push_bin(spectrum, static_cast<long>(k), (has_mirror ? 2.0 : 1.0) * magnitude2 / (gain * gain));
  }
  return spectrum;
}

Spectrum power_spectrum(const Eigen::Ref<const Eigen::VectorXd>& signal, double Omega, int periods) {
  return power_spectrum(as_span(signal), Omega, periods);
}

Spectrum full_spectrum(std::span<const double> x, std::span<const double> y, double Omega, int periods) {
  WHIRL_ASSERT(x.size() == y.size(), "full_spectrum: x and y differ in length");
  check_sampling(x.size(), Omega, periods);
  const std::size_t n = x.size();

  ThreadBuffers& buffers = thread_buffers();
  fftw_complex* in = buffers.complex_in.get(n);
  fftw_complex* out = buffers.complex_out.get(n);

  // Removing the orbit's centre keeps an offset (gravity sag) out of the whirl spectrum.
  const double mean_x = mean_of(x);
  const double mean_y = mean_of(y);
  for (std::size_t j = 0; j < n; ++j) {
    const double w = hann(j, n);
    in[j][0] = (x[j] - mean_x) * w;
    in[j][1] = (y[j] - mean_y) * w;
  }
  // FFTW_FORWARD uses e^{−2πijk/n}, so a forward circle e^{+iωτ} lands on +k.
  fftw_execute_dft(plan_cache().get(PlanKind::complex_forward, static_cast<int>(n)), in, out);

  Spectrum spectrum = empty_spectrum(Omega, periods, true);
  spectrum.mean_x = mean_x;
  spectrum.mean_y = mean_y;
  const double gain = window_sum(n);
  const long count = static_cast<long>(n);
  for (long k = -(count - 1) / 2; k <= count / 2; ++k) {
    const std::size_t index = static_cast<std::size_t>(k < 0 ? k + count : k);
    const double magnitude2 = out[index][0] * out[index][0] + out[index][1] * out[index][1];
    push_bin(spectrum, k, magnitude2 / (gain * gain));
  }
  return spectrum;
}

Spectrum full_spectrum(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& y,
                       double Omega, int periods) {
  return full_spectrum(as_span(x), as_span(y), Omega, periods);
}

std::string frequency_label(double frequency, double Omega, double tolerance, const PeakOptions& options) {
  const double magnitude = std::abs(frequency);
  for (long m = 1; Omega > 0.0 && m <= options.max_denominator; ++m) {
    const long n = std::lround(magnitude * static_cast<double>(m) / Omega);
    if (n < 1 || n > options.max_numerator_per_den * m) continue;
    if (std::abs(magnitude - static_cast<double>(n) * Omega / static_cast<double>(m)) <= tolerance)
      return format_multiple(frequency < 0.0, n, m);
  }
  if (options.natural_frequency && std::abs(magnitude - *options.natural_frequency) <= tolerance)
    return frequency < 0.0 ? "-ω0" : "ω0";
  return fixed(frequency, 3);
}

std::vector<Peak> strong_lines(const std::vector<Peak>& peaks) {
  std::vector<Peak> out;
  for (const Peak& p : peaks)
    if (p.power_db > peaks.front().power_db - strong_line_db) out.push_back(p);
  return out;
}

std::vector<Peak> find_peaks(const Spectrum& spectrum, const PeakOptions& options) {
  const std::vector<double>& p = spectrum.power;
  const std::vector<double>& db = spectrum.power_db;
  std::vector<Peak> peaks;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    if (spectrum.frequency[i] == 0.0 || !(p[i] > p[i - 1] && p[i] >= p[i + 1])) continue;
    // Parabola through the three dB values: exact for a Gaussian-shaped peak, close for Hann's main lobe.
    const double left = db[i - 1], centre = db[i], right = db[i + 1];
    const double curvature = left - 2.0 * centre + right;
    const double offset = curvature < 0.0 ? std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5) : 0.0;
    const double frequency = spectrum.frequency[i] + offset * spectrum.bin_width;
    const double power_db = centre - 0.25 * (left - right) * offset;
    peaks.push_back({frequency, power_db, ""});
  }
  std::stable_sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.power_db > b.power_db; });
  if (!peaks.empty()) {
    const double floor = peaks.front().power_db - options.floor_db;
    std::erase_if(peaks, [floor](const Peak& peak) { return peak.power_db < floor; });
  }
  if (peaks.size() > static_cast<std::size_t>(std::max(options.max_peaks, 0)))
    peaks.resize(static_cast<std::size_t>(std::max(options.max_peaks, 0)));
  for (Peak& peak : peaks)
    peak.label = frequency_label(peak.frequency, spectrum.Omega, spectrum.bin_width / 2.0, options);
  return peaks;
}

}  // namespace whirl
