// The attractor census of one speed (docs/numerics.md, "Attractor census"): which attractors a forced rotor
// has at Ω, how large each one's basin is, and which starts reach it. Starts cover the reachable state space
// by a seeded low-discrepancy (Halton) set — positions in a disc, velocities in a disc — plus named extra
// starts (rest, the states the sweeps hand over); each is integrated on the stroboscopic map Ωτ ≡ 0 until it
// enters a verified neighbourhood of an attractor already found at that speed, strikes the stator, or
// settles (or reaches the transient cap) and is classified like a sweep speed (Newton-verified periodic
// orbits, Lyapunov exponents). Periodic attractors are the same when their refined orbits coincide up to a
// cyclic shift; non-periodic ones when their section-point clouds occupy the same cells. Basin fractions
// count only the sampled starts (a uniform sample of the start region), with Wilson 95% intervals.
// Plain data here; the integration machinery is in analysis/census_core.hpp.
#pragma once

#include <complex>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/response_class.hpp"
#include "integrate/solver.hpp"
#include "model/params.hpp"
#include "model/state.hpp"

namespace whirl {

struct SweepSettings;

struct CensusSettings {
  int starts = 64;                 // sampled starts per speed (Halton points 1 … starts)
  double position_radius = 0.5;    // sampled positions lie in the disc r ≤ this (default: the clearance c)
  double velocity_bound = 0.5;     // sampled velocities lie in the disc |(x', y')| ≤ this
  double match_tol = 1e-6;         // refined periodic orbits coincide: ∞-norm distance below this
  double capture_radius = 0.02;    // a start this near (∞-norm) a known stable orbit's point is tested for capture
  int capture_periods = 16;        // consecutive section points in a known cloud's cells that capture a start
  double cell_size = 0.02;         // the cells of a non-periodic attractor's fingerprint (in each component)
  double cloud_match = 0.8;        // fraction of a new cloud's points in a known cloud's cells that makes it that one
  double branch_tol = 0.05;        // global continuation: a periodic orbit continues one at the next speed this near
  static constexpr int batch = 8;  // starts run against the same known attractors (fixed: thread-count independent)
  static constexpr int max_starts = 4096;
};

// A start of the census. Only `sampled` starts count towards basin fractions.
template <int N>
struct BasicCensusStart {
  Eigen::Matrix<double, N, 1> state = Eigen::Matrix<double, N, 1>::Zero();
  std::string origin;  // "halton-17", "rest", "sweep-up", "sweep-down", …
  bool sampled = false;
};
using CensusStart = BasicCensusStart<4>;

// The Halton points 1 … count in bases 2, 3, 5, 7 mapped to positions r ≤ position_radius (area-uniform) and
// velocities |v| ≤ velocity_bound (area-uniform): the sampled starts, the same on every run.
std::vector<CensusStart> sampled_starts(const CensusSettings& settings);

// The contact-free linear synchronous orbit at Ω scaled by `scale` (its forward whirl circle of radius
// A = UΩ²/√((k − Ω²)² + (dΩ)²), k = mean gain − 1 − α/2, at τ = 0), as an extra start named `origin`.
CensusStart linear_orbit_start(const RotorParams& rotor, const ControllerGains& gains, double Omega, double scale,
                               const std::string& origin);

// The radical inverse of `index` in `base` (the Halton sequence's coordinate), in [0, 1).
double radical_inverse(long index, int base);

struct BasinInterval {  // a basin fraction with its Wilson score interval
  double fraction = 0.0, low = 0.0, high = 0.0;
};
// hits of total with the Wilson score interval at z (1.96: 95%); total 0 gives {0, 0, 1}.
BasinInterval wilson_interval(int hits, int total, double z = 1.959963984540054);

template <int N>
struct BasicCensusAttractor {  // filled by analysis/census_core.hpp, one per attractor (or absorbing outcome) of a
                               // speed
  using Vector = Eigen::Matrix<double, N, 1>;
  int id = 0;                                     // in order of the first start that reached it
  ResponseClass response;                         // struck-stator / diverged / unresolved are absorbing outcomes
  std::vector<Vector> orbit;                      // periodic: the Newton-refined points at Ωτ ≡ 0, in time order
  std::vector<std::complex<double>> multipliers;  // periodic: Floquet multipliers, largest modulus first
  std::vector<Vector> cloud;                      // non-periodic: the section points of its first start
  double max_radius = 0.0;                        // of the first start's recorded periods (for a strike: up to it)
  double contact_fraction = 0.0;                  // of the first start's recorded periods
  double lyapunov = std::numeric_limits<double>::quiet_NaN();          // per unit τ, non-periodic
  double first_struck_tau = std::numeric_limits<double>::quiet_NaN();  // struck-stator: earliest strike
  std::vector<int> starts;  // indices of the starts that reached it (sampled and extra)
  int sampled_hits = 0;
  BasinInterval basin;  // sampled_hits of the census's sampled starts
  bool absorbing() const {
    return response.kind == ResponseKind::struck_stator || response.kind == ResponseKind::diverged ||
           response.kind == ResponseKind::unresolved;
  }
};
using CensusAttractor = BasicCensusAttractor<4>;

struct CensusStartResult {  // one per start, in the order given
  int attractor = -1;       // index into SpeedCensus::attractors
  bool captured = false;    // stopped early in a known attractor's neighbourhood (else run to its classification)
  long periods = 0;         // forcing periods integrated
  double struck_tau = std::numeric_limits<double>::quiet_NaN();
};

template <int N>
struct BasicSpeedCensus {  // filled by analysis/census_core.hpp
  double Omega = 0.0;
  std::vector<BasicCensusAttractor<N>> attractors;
  std::vector<BasicCensusStart<N>> starts;
  std::vector<CensusStartResult> results;
  int sampled = 0;  // how many starts are sampled
  IntegrationStats stats;
};
using SpeedCensus = BasicSpeedCensus<4>;

// The census of the rotor at Ω from `starts` (sampled and extra), classified with `sweep`'s settings at the
// section phase 0; `threads` run a batch's starts together (results do not depend on it).
SpeedCensus rotor_census(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                         const std::vector<CensusStart>& starts, const SweepSettings& sweep,
                         const CensusSettings& settings, int threads);

// Censuses at several speeds, speeds spread over the threads (one thread per speed when there are enough
// speeds, else the starts of each batch): bitwise the same for any thread count. `extra(i)` gives the extra
// starts of speed i (may be empty). `progress(done, total)` after each speed, from worker threads, serialised.
std::vector<SpeedCensus> rotor_censuses(const RotorParams& rotor, const ControllerGains& gains,
                                        const std::vector<double>& omegas,
                                        const std::vector<std::vector<CensusStart>>& extra, const SweepSettings& sweep,
                                        const CensusSettings& settings, int threads,
                                        const std::function<void(int done, int total)>& progress = {});

// A census as bytes and back, bitwise (what MPI ranks send rank 0); decode throws std::runtime_error on
// anything encode did not write.
std::string encode_census(const SpeedCensus& census);
SpeedCensus decode_census(const std::string& bytes);

// The envelope verdict of a speed (docs/numerics.md): every sampled start reaches a safe attractor; a safe
// attractor exists but some starts strike (or reach an unsafe one); or none is safe. An attractor is safe
// when it is not absorbing, its largest radius is at most `radius_limit` and its contact fraction at most
// `contact_limit`.
enum class EnvelopeVerdict { safe, safe_if_reached, no_safe_attractor };
struct SafetyLimits {
  double radius_limit = 0.98;  // pole face: any contact-free or rubbing orbit that stays off it is safe
  double contact_limit = 1.0;  // fraction of the period in contact; 1: rub allowed
};
bool safe_attractor(const CensusAttractor& attractor, const SafetyLimits& limits);
EnvelopeVerdict envelope_verdict(const SpeedCensus& census, const SafetyLimits& limits);
std::string to_string(EnvelopeVerdict verdict);  // "safe", "safe-if-reached", "no-safe-attractor"
// Sampled fraction of starts that do not reach a safe attractor (with its interval).
BasinInterval unsafe_fraction(const SpeedCensus& census, const SafetyLimits& limits);

}  // namespace whirl
