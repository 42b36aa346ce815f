// The attractor census's machinery, generic over a periodically forced hybrid system so that oscillators
// with known basins test the very code the rotor runs through (tests/analysis/attractor_census_test.cpp).
// A Policy supplies the system and what is specific to it:
//   const System& system() const;          double period() const;   double section_time(long k) const;
//   SolverSettings solver() const;          int transient_cap() const; int history() const;
//   bool settled(const std::vector<Vector>& recent, int& hold) const;   // the settle test on recent points
//   CensusCandidate<N> classify(const Vector& at_section) const;        // a settled start, as from τ = 0
// Starts run in fixed batches against the attractors known when the batch began; the batch's new outcomes
// are matched in start order after it. So the result depends on the batch size, never on the thread count.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "analysis/attractor_census.hpp"
#include "analysis/parallel.hpp"
#include "integrate/flow.hpp"

namespace whirl {

// What a start that was not captured turned out to be, from its policy's classification.
template <int N>
struct CensusCandidate {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  ResponseClass response;
  bool stable_periodic = false;           // a converged, stable, Newton-refined orbit (response is period-n)
  std::vector<Vector> orbit;              // its points at the section, in time order
  Matrix monodromy = Matrix::Identity();  // ∂Φ_n/∂P at orbit.front()
  std::vector<std::complex<double>> multipliers;
  std::vector<Vector> cloud;  // recorded section points (non-periodic)
  double max_radius = 0.0, contact_fraction = 0.0;
  double lyapunov = std::numeric_limits<double>::quiet_NaN();
  double end_tau = std::numeric_limits<double>::quiet_NaN();  // absorbing: where the run stopped
  IntegrationStats stats;
};

namespace census_detail {

// A cell of the fingerprint grid: 16 bits per component (N ≤ 4), clamped at the grid's ends.
template <int N>
std::uint64_t cell_key(const Eigen::Matrix<double, N, 1>& v, double h, const Eigen::Matrix<int, N, 1>& shift) {
  static_assert(N <= 4, "cell keys pack 16 bits per component");
  std::uint64_t key = 0;
  for (int i = 0; i < N; ++i) {
    const double c = std::floor(v[i] / h) + shift[i] + 32768.0;
    const auto bits = static_cast<std::uint64_t>(std::clamp(c, 0.0, 65535.0));
    key = (key << 16) | bits;
  }
  return key;
}

// Every cell within one of a point's own in each component (so that a trajectory on the same torus, between
// the recorded points, still lands in the fingerprint).
template <int N>
void add_dilated(std::vector<std::uint64_t>& cells, const Eigen::Matrix<double, N, 1>& v, double h) {
  int total = 1;
  for (int i = 0; i < N; ++i) total *= 3;
  for (int code = 0; code < total; ++code) {
    Eigen::Matrix<int, N, 1> shift;
    int c = code;
    for (int i = 0; i < N; ++i, c /= 3) shift[i] = c % 3 - 1;
    cells.push_back(cell_key<N>(v, h, shift));
  }
}

inline void normalise(std::vector<std::uint64_t>& cells) {
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}

template <int N>
bool in_cells(const std::vector<std::uint64_t>& cells, const Eigen::Matrix<double, N, 1>& v, double h) {
  return std::binary_search(cells.begin(), cells.end(), cell_key<N>(v, h, Eigen::Matrix<int, N, 1>::Zero()));
}

// The smallest ∞-norm distance between two period-n orbits over the cyclic shifts of the second.
template <class Vector>
double cyclic_distance(const std::vector<Vector>& a, const std::vector<Vector>& b) {
  if (a.size() != b.size() || a.empty()) return std::numeric_limits<double>::infinity();
  const std::size_t n = a.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < n; ++s) {
    double worst = 0.0;
    for (std::size_t j = 0; j < n && worst < best; ++j)
      worst = std::max(worst, (a[j] - b[(j + s) % n]).cwiseAbs().maxCoeff());
    best = std::min(best, worst);
  }
  return best;
}

// What a running start is checked against: a stable orbit (its point 0 and monodromy) or a cloud's cells.
template <int N>
struct Known {
  int attractor = 0;  // index into the census's attractors
  bool periodic = false;
  std::vector<Eigen::Matrix<double, N, 1>> points;
  Eigen::Matrix<double, N, N> monodromy = Eigen::Matrix<double, N, N>::Identity();
  std::vector<std::uint64_t> cells;
};

template <int N>
struct StartRun {
  int captured = -1;  // index into the census's attractors, when captured
  Outcome outcome = Outcome::running;
  double end_tau = std::numeric_limits<double>::quiet_NaN();
  double radius = 0.0;  // where the run stopped (a strike's radius)
  long periods = 0;
  Eigen::Matrix<double, N, 1> last = Eigen::Matrix<double, N, 1>::Zero();  // the last section point
  IntegrationStats stats;
};

// Integrate one start on the section until it is captured, stops (strike, divergence, budget), settles or
// reaches the cap. Capture by a stable orbit: within match_tol of its point 0 at once; within capture_radius of
// it, when the deviation obeys the
// orbit's own linearised n-fold map (to 10%) over two consecutive n-period pairs, so the start is in the
// orbit's linear neighbourhood, which a stable orbit attracts. Capture by a cloud: capture_periods
// consecutive section points in its cells.
template <class Policy, int N>
StartRun<N> run_start(const Policy& policy, const Eigen::Matrix<double, N, 1>& start,
                      const std::vector<Known<N>>& known, const CensusSettings& settings) {
  using Vector = Eigen::Matrix<double, N, 1>;
  StartRun<N> out;
  with_integrator(policy.system(), 0.0, start, policy.solver(), policy.period(), [&](auto& integrator) {
    std::vector<Vector> recent;
    const int history = policy.history();
    recent.reserve(history + 1);
    int hold = 0;
    const Known<N>* pending = nullptr;  // the orbit being verified
    Vector deviation = Vector::Zero();
    long pending_from = 0;
    int pairs = 0;
    int cloud = -1, cloud_run = 0;
    out.last = start;
    for (long k = 1; k <= policy.transient_cap(); ++k) {
      if (integrator.advance_to(policy.section_time(k)) != Outcome::running) {
        out.outcome = integrator.outcome();
        out.end_tau = integrator.end_tau();
        const Vector& y = integrator.y();
        out.radius = std::hypot(y[0], y[1]);
        break;
      }
      const Vector& s = integrator.y();
      out.periods = k;
      out.last = s;
      if (pending) {
        const int n = static_cast<int>(pending->points.size());
        if ((k - pending_from) % n == 0) {
          const Vector now = s - pending->points.front();
          const Vector predicted = pending->monodromy * deviation;
          const double size = deviation.cwiseAbs().maxCoeff();
          if ((now - predicted).cwiseAbs().maxCoeff() <= 0.1 * size + 1e-12) {
            deviation = now;
            if (++pairs >= 2) {
              out.captured = pending->attractor;
              break;
            }
          } else {
            pending = nullptr;
          }
        }
      }
      if (!pending) {
        for (const Known<N>& candidate : known) {
          if (!candidate.periodic) continue;
          const Vector d = s - candidate.points.front();
          const double distance = d.cwiseAbs().maxCoeff();
          if (distance < settings.match_tol) {  // on it, to the precision attractors are told apart
            out.captured = candidate.attractor;
            break;
          }
          if (distance < settings.capture_radius) {
            pending = &candidate;
            deviation = d;
            pending_from = k;
            pairs = 0;
            break;
          }
        }
        if (out.captured >= 0) break;
      }
      if (!pending) {
        int here = -1;
        for (const Known<N>& candidate : known)
          if (!candidate.periodic && in_cells<N>(candidate.cells, s, settings.cell_size)) {
            here = candidate.attractor;
            break;
          }
        cloud_run = (here >= 0 && here == cloud) ? cloud_run + 1 : (here >= 0 ? 1 : 0);
        cloud = here;
        if (cloud_run >= settings.capture_periods) {
          out.captured = cloud;
          break;
        }
      }
      if (static_cast<int>(recent.size()) == history) recent.erase(recent.begin());
      recent.push_back(s);
      if (policy.settled(recent, hold)) break;
    }
    out.stats = integrator.stats();
    return 0;
  });
  return out;
}

template <int N>
CensusCandidate<N> absorbing_candidate(const StartRun<N>& run) {
  CensusCandidate<N> c;
  c.response = {run.outcome == Outcome::struck_stator ? ResponseKind::struck_stator
                : run.outcome == Outcome::diverged    ? ResponseKind::diverged
                                                      : ResponseKind::unresolved,
                0};
  c.end_tau = run.end_tau;
  c.max_radius = run.radius;
  return c;
}

// Does the candidate belong to an attractor already listed? Absorbing outcomes by kind, stable orbits by
// their refined points (cyclic shift), clouds by the fraction of their points in the attractor's cells.
template <int N>
int match(const CensusCandidate<N>& c, const BasicSpeedCensus<N>& census, const std::vector<Known<N>>& known,
          const CensusSettings& settings) {
  for (std::size_t a = 0; a < census.attractors.size(); ++a) {
    const BasicCensusAttractor<N>& attractor = census.attractors[a];
    if (attractor.absorbing() || c.response.kind == ResponseKind::struck_stator ||
        c.response.kind == ResponseKind::diverged || c.response.kind == ResponseKind::unresolved) {
      if (attractor.response.kind == c.response.kind) return static_cast<int>(a);
      continue;
    }
    if (c.stable_periodic) {
      if (attractor.response == c.response && cyclic_distance(attractor.orbit, c.orbit) < settings.match_tol)
        return static_cast<int>(a);
    }
  }
  if (c.stable_periodic || c.cloud.empty()) return -1;
  for (const Known<N>& k : known) {
    if (k.periodic) continue;
    int inside = 0;
    for (const auto& p : c.cloud) inside += in_cells<N>(k.cells, p, settings.cell_size);
    if (inside >= settings.cloud_match * static_cast<double>(c.cloud.size())) return k.attractor;
  }
  return -1;
}

}  // namespace census_detail

// The census of one speed. `threads` run each batch's starts together.
template <class Policy, int N>
BasicSpeedCensus<N> run_census(const Policy& policy, double Omega, const std::vector<BasicCensusStart<N>>& starts,
                               const CensusSettings& settings, int threads) {
  using namespace census_detail;
  BasicSpeedCensus<N> census;
  census.Omega = Omega;
  census.starts = starts;
  census.results.resize(starts.size());
  std::vector<Known<N>> known;
  const int count = static_cast<int>(starts.size());
  for (int first = 0; first < count; first += CensusSettings::batch) {
    const int size = std::min(CensusSettings::batch, count - first);
    std::vector<StartRun<N>> runs(size);
    std::vector<CensusCandidate<N>> candidates(size);
    parallel_for(size, threads, [&](int i) {
      runs[i] = run_start<Policy, N>(policy, starts[first + i].state, known, settings);
      if (runs[i].captured >= 0) return;
      if (runs[i].outcome != Outcome::running)
        candidates[i] = absorbing_candidate(runs[i]);
      else
        candidates[i] = policy.classify(runs[i].last);
    });
    for (int i = 0; i < size; ++i) {  // in start order: what is found first gets the lower index
      const int index = first + i;
      CensusStartResult& result = census.results[index];
      result.periods = runs[i].periods;
      census.stats += runs[i].stats;
      int attractor = runs[i].captured;
      result.captured = attractor >= 0;
      if (attractor < 0) {
        const CensusCandidate<N>& c = candidates[i];
        census.stats += c.stats;
        attractor = match(c, census, known, settings);
        if (attractor < 0) {
          attractor = static_cast<int>(census.attractors.size());
          BasicCensusAttractor<N> a;
          a.id = attractor;
          a.response = c.response;
          a.orbit = c.orbit;
          a.multipliers = c.multipliers;
          if (!c.stable_periodic) a.cloud = c.cloud;
          a.max_radius = c.max_radius;
          a.contact_fraction = c.contact_fraction;
          a.lyapunov = c.lyapunov;
          census.attractors.push_back(std::move(a));
          if (c.stable_periodic) {
            Known<N> k;
            k.attractor = attractor;
            k.periodic = true;
            k.points = c.orbit;
            k.monodromy = c.monodromy;
            known.push_back(std::move(k));
          } else if (!c.cloud.empty()) {
            Known<N> k;
            k.attractor = attractor;
            for (const auto& p : c.cloud) add_dilated<N>(k.cells, p, settings.cell_size);
            normalise(k.cells);
            known.push_back(std::move(k));
          }
        } else if (!c.stable_periodic && !c.cloud.empty()) {
          // A cloud matched to a known one widens its fingerprint (a chaotic set is sampled, not covered).
          for (Known<N>& k : known)
            if (!k.periodic && k.attractor == attractor) {
              for (const auto& p : c.cloud) add_dilated<N>(k.cells, p, settings.cell_size);
              normalise(k.cells);
            }
        }
        if (census.attractors[attractor].response.kind == ResponseKind::struck_stator) {
          result.struck_tau = c.end_tau;
          double& first_tau = census.attractors[attractor].first_struck_tau;
          if (!(first_tau <= c.end_tau)) first_tau = c.end_tau;
          census.attractors[attractor].max_radius = std::max(census.attractors[attractor].max_radius, c.max_radius);
        }
      }
      result.attractor = attractor;
      census.attractors[attractor].starts.push_back(index);
      if (starts[index].sampled) census.attractors[attractor].sampled_hits += 1;
    }
  }
  for (const auto& s : starts) census.sampled += s.sampled;
  for (auto& a : census.attractors) a.basin = wilson_interval(a.sampled_hits, census.sampled);
  return census;
}

}  // namespace whirl
