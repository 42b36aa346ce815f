#include "integrate/stroboscope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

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

  // Transient: one period at a time, testing the settle criterion on a short history of section points.
  const long first = phase > 0.0 ? 0 : 1;  // the first section time after τ = 0
  constexpr int history_size = 48;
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
