#include "analysis/drop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/spectrum.hpp"
#include "base/stopwatch.hpp"
#include "integrate/flow.hpp"

namespace whirl {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// The contact time of `contacts` inside [a, b].
double contact_time_in(const std::vector<ContactInterval>& contacts, double a, double b) {
  double total = 0.0;
  for (const ContactInterval& c : contacts) total += std::max(0.0, std::min(c.end, b) - std::max(c.start, a));
  return total;
}

// Whirl direction, rate, turns and the spectrum's strongest line over the history rows from `first`.
void judge_whirl(DropOutcome& o, std::size_t first, int per_period, double dtau) {
  const std::vector<HistorySample>& h = o.history;
  const std::size_t available = h.size() - first;
  if (available < 2) return;
  double momentum = 0.0, turned = 0.0;
  for (std::size_t i = first; i < h.size(); ++i) {
    const State& s = h[i].s;
    momentum += s[0] * s[3] - s[1] * s[2];
    if (i > first) {
      const State& p = h[i - 1].s;
      turned += std::atan2(p[0] * s[1] - p[1] * s[0], p[0] * s[0] + p[1] * s[1]);  // the angle from p to s
    }
  }
  o.angular_momentum = momentum / static_cast<double>(available);
  o.window_turns = turned / two_pi;
  o.mean_whirl_rate = turned / (dtau * static_cast<double>(available - 1));
  o.whirl_direction = o.angular_momentum > 1e-9 ? "forward" : o.angular_momentum < -1e-9 ? "backward" : "none";
  const int periods = static_cast<int>(available / static_cast<std::size_t>(per_period));
  if (periods < 2) return;
  const std::size_t count = static_cast<std::size_t>(periods) * static_cast<std::size_t>(per_period);
  std::vector<double> x(count), y(count);
  for (std::size_t i = 0; i < count; ++i) {
    x[i] = h[h.size() - count + i].s[0];
    y[i] = h[h.size() - count + i].s[1];
  }
  // The rows are per_period to a sampling "period" dtau·per_period: bin k lies at k·(2π/(dtau·per_period))/periods.
  const Spectrum spectrum = full_spectrum(x, y, two_pi / (dtau * per_period), periods);
  std::size_t best = 0;
  bool found = false;
  for (std::size_t k = 0; k < spectrum.power.size(); ++k) {
    if (spectrum.frequency[k] == 0.0) continue;
    if (!found || spectrum.power[k] > spectrum.power[best]) {
      best = k;
      found = true;
    }
  }
  if (found && spectrum.power[best] > 0.0) o.whirl_frequency = spectrum.frequency[best];
}

}  // namespace

DropOutcome run_drop(const RotorParams& rotor, const ControllerGains& gains, const DropSettings& settings) {
  Stopwatch clock;
  DropOutcome o;
  o.Omega = settings.Omega;
  o.tau_drop = settings.tau_drop;
  o.duration = settings.duration;
  o.deceleration = settings.deceleration;
  o.supply = settings.supply == MagnetSupply::bias_only ? "bias-only" : "off";
  const SpeedResult settled =
      analyse_speed(rotor, gains, settings.Omega, settings.sweep.simulation.initial_state, settings.sweep);
  o.start_class = settled.classification.response;
  o.stats = settled.stats;
  const double Omega = settings.Omega, tau_d = settings.tau_drop, tau_end = tau_d + settings.duration;
  const double phase0 = settings.sweep.simulation.section_phase;
  const SpeedRamp before{0.0, phase0, Omega, 0.0};
  const SpeedRamp after{tau_d, before.phase_at(tau_d), Omega, -settings.deceleration};
  // Rows at a fixed step: per_period to the forcing period, or to the contact's own period 2π/√Kc when shorter
  // (a rotor rolling on a stiff ring rings faster than it spins).
  const int per_period = std::max(4, settings.samples_per_period);
  const double fastest = std::max({Omega, std::sqrt(rotor.Kc), 1e-3});
  const double dtau = two_pi / (fastest * per_period);
  const long samples = static_cast<long>(std::floor(tau_end / dtau)) + 1;  // the settled motion is judged on it
  TransientRecorder recorder(
      rotor, [&](double tau) { return tau < tau_d ? Omega : after.Omega_at(tau); },
      [&](double tau) { return static_cast<long>(std::floor(tau * fastest / two_pi)); },
      [dtau](long j) { return dtau * static_cast<double>(j); }, samples);
  if (settled.classification.response.kind == ResponseKind::struck_stator) {
    o.outcome = Outcome::struck_stator;  // before the drop: there is no levitated state to drop from
  } else {
    State state = settled.final_state;
    const SolverSettings& solver = settings.sweep.simulation.solver;
    const double period = two_pi / Omega;
    if (tau_d > 0.0) {
      const RampSystem levitated(rotor, gains, before, MagnetSupply::normal);
      with_integrator(levitated, 0.0, state, solver, period, [&](auto& integrator) {
        integrator.advance_to(tau_d, recorder);
        o.outcome = integrator.outcome();
        o.stats += integrator.stats();
        state = integrator.y();
      });
    }
    if (o.outcome == Outcome::running) {
      const RampSystem dropped(rotor, gains, after, settings.supply);
      with_integrator(dropped, tau_d, state, with_budget_left(solver, o.stats), period, [&](auto& integrator) {
        integrator.advance_to(tau_end, recorder);
        o.outcome = integrator.outcome();
        o.stats += integrator.stats();
      });
    }
  }
  o.max_radius = recorder.max_radius();
  // The contacts after the drop (one in progress at τ_d counts from its start).
  std::vector<ContactInterval> contacts;
  for (const ContactInterval& c : recorder.contacts())
    if (c.end > tau_d) contacts.push_back(c);
  for (const ContactInterval& c : contacts)
    if (c.max_force > o.max_contact_force) o.max_contact_force = c.max_force;
  if (o.max_contact_force > 0.0) o.max_contact_force_tau = recorder.max_contact_force_tau();
  if (!contacts.empty()) {
    o.first_impact_tau = contacts.front().start;
    o.first_impact_speed = contacts.front().impact_speed;
    o.first_impact_force = contacts.front().max_force;
    const bool held = o.outcome == Outcome::running && contacts.back().end >= tau_end - 1e-9 * tau_end;
    o.bounces = static_cast<int>(contacts.size()) - (held ? 1 : 0);
    if (held) o.sustained_contact_tau = contacts.back().start;
  }
  o.contacts = contacts;
  o.history = recorder.history();
  // The settled motion: the last part of what was run after the drop (up to a strike, when it struck).
  o.end_tau = o.outcome == Outcome::running ? tau_end : o.history.empty() ? 0.0 : o.history.back().tau;
  const double window_start = o.end_tau - settings.settle_fraction * std::max(0.0, o.end_tau - tau_d);
  if (o.end_tau > window_start)
    o.contact_fraction = contact_time_in(contacts, window_start, o.end_tau) / (o.end_tau - window_start);
  std::size_t first = 0;
  while (first < o.history.size() && o.history[first].tau < window_start) ++first;
  o.whirl_direction = "none";
  judge_whirl(o, first, per_period, dtau);
  switch (o.outcome) {
    case Outcome::struck_stator: o.settled_state = "struck-stator"; break;
    case Outcome::diverged: o.settled_state = "diverged"; break;
    case Outcome::step_budget_exhausted:
    case Outcome::step_size_underflow: o.settled_state = "unresolved"; break;
    case Outcome::running:
      if (o.contact_fraction < 0.99)
        o.settled_state = "bouncing";
      else if (std::abs(o.window_turns) >= 1.0)
        o.settled_state = o.window_turns < 0.0 ? "full backward whirl" : "full forward whirl";
      else
        o.settled_state = "rolling";
      break;
  }
  if (!settings.keep_history) o.history.clear();
  o.seconds = clock.seconds();
  return o;
}

}  // namespace whirl
