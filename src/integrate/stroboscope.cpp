#include "integrate/stroboscope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "integrate/flow.hpp"
#include "integrate/observers.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

double section_time(double Omega, double phase, long k) {
  return (2.0 * std::numbers::pi * static_cast<double>(k) + phase) / Omega;
}

int repeating_period(const std::vector<State>& recent, double tol, int max_period) {
  const int size = static_cast<int>(recent.size());
  for (int n = 1; n <= max_period && 3 * n <= size; ++n) {
    bool repeats = true;
    for (int j = 0; j < 2 * n && repeats; ++j) {
      const State& a = recent[size - 1 - j];
      const State& b = recent[size - 1 - j - n];
      repeats = (a - b).cwiseAbs().maxCoeff() < tol;
    }
    if (repeats) return n;
  }
  return 0;
}

namespace {

// The bump weights of a window of `count` points, normalised to sum 1 (computed once per thread and size).
const std::vector<double>& bump_weights(int count) {
  thread_local std::vector<double> weights;
  if (static_cast<int>(weights.size()) == count) return weights;
  weights.resize(count);
  double total = 0.0;
  for (int j = 0; j < count; ++j) {
    const double t = static_cast<double>(j + 1) / static_cast<double>(count + 1);
    weights[j] = std::exp(-1.0 / (t * (1.0 - t)));
    total += weights[j];
  }
  for (double& w : weights) w /= total;
  return weights;
}

}  // namespace

CloudStatistics cloud_statistics(const State* points, int count) {
  const std::vector<double>& weights = bump_weights(count);
  CloudStatistics stats;
  for (int j = 0; j < count; ++j) stats.mean += weights[j] * points[j];
  State square = State::Zero();
  for (int j = 0; j < count; ++j) square += weights[j] * (points[j] - stats.mean).cwiseAbs2();
  stats.spread = square.cwiseSqrt();
  return stats;
}

bool cloud_settled(const std::vector<State>& recent, double tol, int window) {
  const int size = static_cast<int>(recent.size());
  if (window < 1 || size < 2 * window) return false;
  const CloudStatistics older = cloud_statistics(recent.data() + size - 2 * window, window);
  const CloudStatistics newer = cloud_statistics(recent.data() + size - window, window);
  const double allowed = tol * newer.spread.norm();
  return (older.mean - newer.mean).cwiseAbs().maxCoeff() <= allowed &&
         (older.spread - newer.spread).cwiseAbs().maxCoeff() <= allowed;
}

namespace {

template <class Integrator>
OrbitRun run(Integrator& integrator, double Omega, const SimulationSettings& settings) {
  const double phase = settings.section_phase;
  OrbitRun result;
  result.Omega = Omega;
  result.end_tau = std::numeric_limits<double>::quiet_NaN();

  // The transient's largest radius matters only when the run ends in a strike: the pole faces are the
  // square |x|, |y| = 0.98, so the rotor may have swung wider (towards a corner) before it struck.
  ContactStatistics transient_contact;
  auto stopped = [&]() {
    result.outcome = integrator.outcome();
    result.end_tau = integrator.end_tau();
    result.stats = integrator.stats();
    if (result.outcome == Outcome::struck_stator) {
      const State& y = integrator.y();
      result.max_radius =
          std::max({result.max_radius, transient_contact.max_radius(), std::sqrt(y[0] * y[0] + y[1] * y[1])});
    }
    return result;
  };
  if (integrator.outcome() != Outcome::running) return stopped();

  // Transient: one period at a time, testing the settle criteria on a history of section points (the
  // repeating test looks at the newest 3 · max_settle_period of them at most, the cloud test at 2 windows).
  const long first = phase > 0.0 ? 0 : 1;  // the first section time after τ = 0
  const bool cloud = settings.settle_cloud_tol > 0.0;
  const int history_size = cloud ? 2 * cloud_window : 3 * max_settle_period;
  int cloud_passes = 0;
  std::vector<State> recent;
  recent.reserve(history_size + 1);
  long k = first;
  for (; k < first + settings.transient_periods; ++k) {
    if (integrator.advance_to(section_time(Omega, phase, k), transient_contact) != Outcome::running) {
      result.transient_periods = static_cast<int>(k - first);
      return stopped();
    }
    if (static_cast<int>(recent.size()) == history_size) recent.erase(recent.begin());
    recent.push_back(integrator.y());
    if (k - first + 1 >= settings.min_transient_periods) {
      const int n = repeating_period(recent, settings.settle_tol);
      if (n > 0) {
        result.settled = true;
        result.settled_period = n;
        ++k;
        break;
      }
      cloud_passes = cloud && cloud_settled(recent, settings.settle_cloud_tol) ? cloud_passes + 1 : 0;
      if (cloud_passes >= cloud_hold) {
        result.settled = true;
        ++k;
        break;
      }
    }
  }
  result.transient_periods = static_cast<int>(k - first);

  // Recording: section points at exact section times, with the time series and contact statistics.
  const double tau_start = integrator.t();
  const double period = 2.0 * std::numbers::pi / Omega;
  const int samples = settings.samples_per_period > 0 ? settings.samples_per_period * settings.section_points : 0;
  TimeSeriesRecorder series(tau_start, samples > 0 ? period / settings.samples_per_period : 1.0, samples);
  ContactStatistics contact;
  ObserverSet observers(series, contact);
  result.section.reserve(settings.section_points);
  for (int i = 0; i < settings.section_points; ++i, ++k) {
    const double tau = section_time(Omega, phase, k);
    if (integrator.advance_to(tau, observers) != Outcome::running) break;
    result.section.push_back(integrator.y());
    result.section_tau.push_back(tau);
  }
  result.series_tau = series.tau();
  result.series = series.states();
  result.max_radius = contact.max_radius();
  result.contact_fraction = contact.contact_fraction();
  return stopped();
}

}  // namespace

OrbitRun run_orbit(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                   const SimulationSettings& settings) {
  const RotorSystem system(rotor, gains, Omega);
  return with_integrator(system, 0.0, settings.initial_state, settings.solver, forcing_period(Omega),
                         [&](auto& integrator) { return run(integrator, Omega, settings); });
}

}  // namespace whirl
