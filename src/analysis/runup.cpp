#include "analysis/runup.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/spectrum.hpp"
#include "base/stopwatch.hpp"
#include "integrate/flow.hpp"
#include "model/ramp_system.hpp"

namespace whirl {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

std::string verdict_of(const RampOutcome& o) {
  switch (o.outcome) {
    case Outcome::struck_stator: return "strikes-stator";
    case Outcome::diverged: return "diverged";
    case Outcome::step_budget_exhausted:
    case Outcome::step_size_underflow: return "unresolved";
    case Outcome::running: break;
  }
  return o.contacts > 0 ? "contacts" : "passes";
}

// The ramp's largest radius over the `span` forcing periods from the one in which it passes Omega (a period-n
// steady state repeats over n periods), and the speeds those periods cover (`lo`, `hi`, in either order).
double ramp_radius_near(const RampOutcome& o, double Omega, int span, double& lo, double& hi) {
  const std::size_t n = o.envelope_radius.size();
  lo = hi = Omega;
  if (n == 0) return 0.0;
  const bool up = o.to > o.from;
  std::size_t at = 0;
  while (at + 1 < n && (up ? o.envelope_Omega[at + 1] <= Omega : o.envelope_Omega[at + 1] >= Omega)) ++at;
  const std::size_t last = std::min(n - 1, at + static_cast<std::size_t>(std::max(1, span)) - 1);
  lo = o.envelope_Omega[at];
  hi = last + 1 < n ? o.envelope_Omega[last + 1] : o.from + (up ? 1.0 : -1.0) * o.rate * o.end_tau;
  return *std::max_element(o.envelope_radius.begin() + static_cast<long>(at),
                           o.envelope_radius.begin() + static_cast<long>(last) + 1);
}

// Whether Omega lies on the part of the ramp that was run (between from and where it ended).
bool reached(const RampOutcome& o, double Omega) {
  const double end = o.from + (o.to > o.from ? 1.0 : -1.0) * o.rate * o.end_tau;
  return o.to > o.from ? Omega >= o.from && Omega <= end : Omega <= o.from && Omega >= end;
}

}  // namespace

void compare_ramp_with_branch(RampOutcome& o, const ChainResult& chain, double tolerance) {
  o.branch.clear();
  o.left_branch_Omega.reset();
  std::vector<const SpeedResult*> speeds;
  for (const SpeedResult& s : chain.speeds) speeds.push_back(&s);
  std::stable_sort(speeds.begin(), speeds.end(), [&](const SpeedResult* a, const SpeedResult* b) {
    return o.to > o.from ? a->Omega < b->Omega : a->Omega > b->Omega;  // in the ramp's order
  });
  auto agrees = [&](double ramp, double steady) {
    return std::abs(ramp - steady) <= std::max(tolerance * steady, ramp_branch_floor);
  };
  for (const SpeedResult* s : speeds) {
    if (!reached(o, s->Omega)) continue;
    RampBranchPoint p;
    p.Omega = s->Omega;
    p.steady = s->classification.response;
    p.steady_radius = s->max_radius;
    double lo = 0.0, hi = 0.0;
    p.ramp_radius =
        ramp_radius_near(o, s->Omega, p.steady.kind == ResponseKind::periodic ? p.steady.period : 1, lo, hi);
    if (lo > hi) std::swap(lo, hi);
    if (p.steady.kind == ResponseKind::struck_stator || p.steady.kind == ResponseKind::diverged) {
      p.on_branch = false;  // the steady state strikes here and the ramp does not (yet): it rides through
    } else {
      // On the branch when it agrees with the steady state at this speed or at any chain speed the same forcing
      // periods cover (a period spans ΔΩ = 2πR/Ω, over which a steep branch changes more than the tolerance).
      p.on_branch = agrees(p.ramp_radius, p.steady_radius);
      for (const SpeedResult* other : speeds)
        if (!p.on_branch && other->Omega >= lo && other->Omega <= hi &&
            other->classification.response.kind != ResponseKind::struck_stator &&
            other->classification.response.kind != ResponseKind::diverged)
          p.on_branch = agrees(p.ramp_radius, other->max_radius);
    }
    if (!p.on_branch && !o.left_branch_Omega) o.left_branch_Omega = p.Omega;
    o.branch.push_back(p);
  }
}

double ramp_periods(double from, double to, double rate) {
  return std::abs(to * to - from * from) / (2.0 * rate) / two_pi;
}

SpeedResult settle_at(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                      const SweepSettings& settings) {
  return analyse_speed(rotor, gains, Omega, settings.simulation.initial_state, settings);
}

RampOutcome run_ramp(const RotorParams& rotor, const ControllerGains& gains, double from, double to, double rate,
                     const State& start, double phase0, const RunupSettings& settings) {
  Stopwatch clock;
  RampOutcome o;
  o.from = from;
  o.to = to;
  o.rate = rate;
  o.duration = std::abs(to - from) / rate;
  const SpeedRamp ramp{0.0, phase0, from, to > from ? rate : -rate};
  const RampSystem system(rotor, gains, ramp);
  const int per_period = std::max(1, settings.samples_per_period);
  const bool record = settings.keep_history || settings.spectrogram;
  const long samples = record ? static_cast<long>(std::floor(ramp_periods(from, to, rate) * per_period)) + 1 : 0;
  TransientRecorder recorder(
      rotor, [ramp](double tau) { return ramp.Omega_at(tau); },
      [ramp](double tau) { return static_cast<long>(std::floor((ramp.phase_at(tau) - ramp.phase0) / two_pi)); },
      [ramp, per_period](long j) { return ramp.tau_at_advance(two_pi * static_cast<double>(j) / per_period); },
      samples);
  with_integrator(system, 0.0, start, settings.sweep.simulation.solver, two_pi / std::max(from, to),
                  [&](auto& integrator) {
                    integrator.advance_to(o.duration, recorder);
                    o.outcome = integrator.outcome();
                    o.end_tau = o.outcome == Outcome::running ? o.duration : integrator.end_tau();
                    o.stats = integrator.stats();
                  });
  if (o.outcome == Outcome::struck_stator) {
    o.strike_tau = o.end_tau;
    o.strike_Omega = ramp.Omega_at(o.end_tau);
  }
  o.max_radius = recorder.max_radius();
  o.max_radius_tau = recorder.max_radius_tau();
  o.max_radius_Omega = ramp.Omega_at(o.max_radius_tau);
  o.contact_time = recorder.contact_time();
  o.contacts = static_cast<int>(recorder.contacts().size());
  if (o.contacts > 0) {
    o.first_contact_tau = recorder.contacts().front().start;
    o.first_contact_Omega = ramp.Omega_at(o.first_contact_tau);
  }
  o.max_contact_force = recorder.max_contact_force();
  if (o.max_contact_force > 0.0) o.max_contact_force_Omega = ramp.Omega_at(recorder.max_contact_force_tau());
  const std::vector<double>& envelope = recorder.envelope();
  o.envelope_radius = envelope;
  o.envelope_Omega.resize(envelope.size());
  for (std::size_t k = 0; k < envelope.size(); ++k)
    o.envelope_Omega[k] = ramp.Omega_at(ramp.tau_at_advance(two_pi * static_cast<double>(k)));
  o.history = std::move(recorder.history());
  if (settings.spectrogram) o.spectrogram = ramp_spectrogram(o, per_period, SpectrogramSettings{});
  if (!settings.keep_history) o.history = {};
  o.verdict = verdict_of(o);
  o.seconds = clock.seconds();
  return o;
}

namespace {

// The short-time spectrum of the `periods` forcing periods of history from row `start`.
ShortTimeSpectrum window_spectrum(const RampOutcome& ramp, std::size_t start, std::size_t per_period, int periods) {
  const std::size_t window = per_period * static_cast<std::size_t>(periods);
  std::vector<double> x(window), y(window);
  for (std::size_t i = 0; i < window; ++i) {
    x[i] = ramp.history[start + i].s[0];
    y[i] = ramp.history[start + i].s[1];
  }
  ShortTimeSpectrum column;
  column.omega_from = ramp.history[start].Omega;
  column.omega_to = ramp.history[start + window - 1].Omega;
  column.omega_mid = ramp.history[start + window / 2].Omega;
  column.periods = periods;
  const Spectrum s = full_spectrum(x, y, column.omega_mid, periods);
  column.bin_width = s.bin_width;
  column.frequency = s.frequency;
  column.power_db = s.power_db;
  return column;
}

}  // namespace

std::vector<ShortTimeSpectrum> ramp_spectrogram(const RampOutcome& ramp, int samples_per_period, int window_periods) {
  std::vector<ShortTimeSpectrum> out;
  const auto per = static_cast<std::size_t>(std::max(1, samples_per_period));
  const int periods = std::max(2, window_periods);
  const std::size_t window = per * static_cast<std::size_t>(periods);
  if (window < 4) return out;
  for (std::size_t start = 0; start + window <= ramp.history.size(); start += window)
    out.push_back(window_spectrum(ramp, start, per, periods));
  return out;
}

int spectrogram_window_periods(double Omega, double rate, const SpectrogramSettings& settings) {
  const double balanced = std::abs(Omega) / std::sqrt(two_pi * std::abs(rate));
  const double n = std::isfinite(balanced) ? std::round(balanced) : settings.max_periods;
  return static_cast<int>(std::clamp(n, static_cast<double>(settings.min_periods),
                                     static_cast<double>(std::max(settings.min_periods, settings.max_periods))));
}

std::vector<ShortTimeSpectrum> ramp_spectrogram(const RampOutcome& ramp, int samples_per_period,
                                                const SpectrogramSettings& settings) {
  std::vector<ShortTimeSpectrum> out;
  const auto per = static_cast<std::size_t>(std::max(1, samples_per_period));
  if (per * static_cast<std::size_t>(std::max(2, settings.min_periods)) < 4) return out;
  for (std::size_t start = 0; start < ramp.history.size();) {
    const int periods = std::max(2, spectrogram_window_periods(ramp.history[start].Omega, ramp.rate, settings));
    if (start + per * static_cast<std::size_t>(periods) > ramp.history.size()) break;
    out.push_back(window_spectrum(ramp, start, per, periods));
    start += per * static_cast<std::size_t>(std::max(1, periods / std::max(1, settings.hops_per_window)));
  }
  return out;
}

RampOutcome ramp_from_settled(const RotorParams& rotor, const ControllerGains& gains, double from, double to,
                              double rate, const SpeedResult& settled, const RunupSettings& settings) {
  RampOutcome o;
  const ResponseKind kind = settled.classification.response.kind;
  if (kind == ResponseKind::struck_stator || kind == ResponseKind::diverged || kind == ResponseKind::unresolved) {
    o.from = from;
    o.to = to;
    o.rate = rate;
    o.duration = std::abs(to - from) / rate;
    o.verdict = "struck-at-start";
    o.outcome = kind == ResponseKind::struck_stator ? Outcome::struck_stator : Outcome::diverged;
    o.stats = settled.stats;
  } else {
    o = run_ramp(rotor, gains, from, to, rate, settled.final_state, settings.sweep.simulation.section_phase, settings);
  }
  o.start_class = settled.classification.response;
  o.start_radius = settled.max_radius;
  return o;
}

std::vector<RampOutcome> run_runup(const RotorParams& rotor, const ControllerGains& gains, double from, double to,
                                   const std::vector<double>& rates, const RunupSettings& settings) {
  const SpeedResult settled = settle_at(rotor, gains, from, settings.sweep);
  std::optional<ChainResult> chain;
  if (settings.branch_speeds >= 2) {
    ChainSpec spec;
    spec.gains = gains;
    spec.direction = to > from ? Direction::up : Direction::down;
    const double lo = std::min(from, to), hi = std::max(from, to);
    for (int i = 0; i < settings.branch_speeds; ++i)
      spec.omegas.push_back(i == settings.branch_speeds - 1 ? hi : lo + (hi - lo) * i / (settings.branch_speeds - 1));
    chain = run_sweeps(rotor, {spec}, settings.sweep, 1).front();
  }
  std::vector<RampOutcome> outcomes;
  for (double rate : rates) {
    RampOutcome o = ramp_from_settled(rotor, gains, from, to, rate, settled, settings);
    if (chain && o.verdict != "struck-at-start") compare_ramp_with_branch(o, *chain, settings.branch_tolerance);
    outcomes.push_back(std::move(o));
  }
  return outcomes;
}

}  // namespace whirl
