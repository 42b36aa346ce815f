#include "pipeline/strike_trace.hpp"

#include <cmath>
#include <numbers>

namespace whirl {

std::optional<StrikeTrace> trace_to_strike(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                                           const SimulationSettings& settings, double strike_tau, int samples,
                                           int max_periods) {
  if (!std::isfinite(strike_tau) || strike_tau <= 0.0) return std::nullopt;
  const double period = 2.0 * std::numbers::pi / Omega;
  const int periods = static_cast<int>(std::ceil(strike_tau / period)) + 1;
  SimulationSettings s = settings;
  // The skipped periods still run (as a transient with an impossible settle test), so the trajectory is the
  // same one; only the recording starts late.
  s.transient_periods = std::max(0, periods - max_periods);
  s.min_transient_periods = s.transient_periods;
  s.settle_tol = 0.0;
  s.section_points = periods - s.transient_periods + 1;
  s.samples_per_period = samples;
  const OrbitRun run = run_orbit(rotor, gains, Omega, s);
  if (run.outcome == Outcome::running) return std::nullopt;
  StrikeTrace trace;
  trace.tau = run.series_tau;
  trace.states = run.series;
  trace.strike_tau = run.end_tau;
  trace.periods_skipped = s.transient_periods;
  return trace;
}

}  // namespace whirl
