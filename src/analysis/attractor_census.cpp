#include "analysis/attractor_census.hpp"

#include <cmath>
#include <mutex>
#include <numbers>

#include "analysis/byte_record.hpp"
#include "analysis/census_core.hpp"
#include "analysis/parallel.hpp"
#include "analysis/sweep.hpp"
#include "integrate/stroboscope.hpp"
#include "model/rotor_system.hpp"

namespace whirl {

double radical_inverse(long index, int base) {
  double inverse = 0.0, scale = 1.0 / base;
  for (long i = index; i > 0; i /= base, scale /= base) inverse += static_cast<double>(i % base) * scale;
  return inverse;
}

std::vector<CensusStart> sampled_starts(const CensusSettings& settings) {
  std::vector<CensusStart> starts;
  starts.reserve(settings.starts);
  for (int i = 1; i <= settings.starts; ++i) {
    const double r = settings.position_radius * std::sqrt(radical_inverse(i, 2));
    const double angle = 2.0 * std::numbers::pi * radical_inverse(i, 3);
    const double v = settings.velocity_bound * std::sqrt(radical_inverse(i, 5));
    const double heading = 2.0 * std::numbers::pi * radical_inverse(i, 7);
    CensusStart start;
    start.state << r * std::cos(angle), r * std::sin(angle), v * std::cos(heading), v * std::sin(heading);
    start.origin = "halton-" + std::to_string(i);
    start.sampled = true;
    starts.push_back(std::move(start));
  }
  return starts;
}

CensusStart linear_orbit_start(const RotorParams& rotor, const ControllerGains& gains, double Omega, double scale,
                               const std::string& origin) {
  const double k = linear_stiffness(rotor, gains.mean_gain());
  const double amplitude = scale * rotor.U * Omega * Omega / std::hypot(k - Omega * Omega, gains.d * Omega);
  const double lag = std::atan2(gains.d * Omega, k - Omega * Omega);  // x = A cos(Ωτ − lag), y = A sin(Ωτ − lag)
  CensusStart start;
  start.state << amplitude * std::cos(lag), -amplitude * std::sin(lag), amplitude * Omega * std::sin(lag),
      amplitude * Omega * std::cos(lag);
  start.origin = origin;
  return start;
}

BasinInterval wilson_interval(int hits, int total, double z) {
  if (total <= 0) return {0.0, 0.0, 1.0};
  const double n = total, p = hits / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At 0 and at all the bounds are exactly 0 and 1; the formula leaves a rounding residue there.
  return {p, hits == 0 ? 0.0 : std::max(0.0, centre - half), hits == total ? 1.0 : std::min(1.0, centre + half)};
}

namespace {

// The rotor at one speed, for the census core: the sweep's settle test and classification at phase 0.
class RotorCensusPolicy {
 public:
  using System = RotorSystem;
  RotorCensusPolicy(const RotorParams& rotor, const ControllerGains& gains, double Omega, const SweepSettings& sweep)
      : system_(rotor, gains, Omega), rotor_(rotor), gains_(gains), Omega_(Omega), sweep_(sweep) {
    // The census's own loop ran the transient: the classification records and decides at once, at phase 0.
    classify_settings_ = sweep;
    classify_settings_.simulation.section_phase = 0.0;
    classify_settings_.simulation.transient_periods = 0;
    classify_settings_.simulation.min_transient_periods = 0;
    classify_settings_.keep_series = false;
    classify_settings_.continue_periodic = false;
  }
  const System& system() const { return system_; }
  double period() const { return forcing_period(Omega_); }
  double section_time(long k) const { return whirl::section_time(Omega_, 0.0, k); }
  SolverSettings solver() const { return sweep_.simulation.solver; }
  int transient_cap() const { return sweep_.simulation.transient_periods; }
  int history() const { return cloud() ? 2 * cloud_window : 3 * max_settle_period; }
  bool settled(const std::vector<State>& recent, int& hold) const {
    if (repeating_period(recent, sweep_.simulation.settle_tol) > 0) return true;
    hold = cloud() && cloud_settled(recent, sweep_.simulation.settle_cloud_tol) ? hold + 1 : 0;
    return hold >= cloud_hold;
  }
  CensusCandidate<4> classify(const State& at_section) const {
    const SpeedResult speed = analyse_speed(rotor_, gains_, Omega_, at_section, classify_settings_);
    const Classification& c = speed.classification;
    CensusCandidate<4> candidate;
    candidate.response = c.response;
    candidate.stable_periodic = c.response.kind == ResponseKind::periodic && c.orbit.stable();
    if (candidate.stable_periodic) {
      candidate.orbit = c.orbit.points;
      candidate.monodromy = c.orbit.monodromy;
      candidate.multipliers = c.orbit.multipliers;
    } else {
      candidate.cloud = speed.section;
    }
    candidate.max_radius = speed.max_radius;
    candidate.contact_fraction = speed.contact_fraction;
    candidate.lyapunov = c.lyapunov;
    candidate.end_tau = speed.end_tau;
    candidate.stats = speed.stats;
    return candidate;
  }

 private:
  bool cloud() const { return sweep_.simulation.settle_cloud_tol > 0.0; }
  RotorSystem system_;
  RotorParams rotor_;
  ControllerGains gains_;
  double Omega_;
  SweepSettings sweep_;
  SweepSettings classify_settings_;
};

}  // namespace

SpeedCensus rotor_census(const RotorParams& rotor, const ControllerGains& gains, double Omega,
                         const std::vector<CensusStart>& starts, const SweepSettings& sweep,
                         const CensusSettings& settings, int threads) {
  const RotorCensusPolicy policy(rotor, gains, Omega, sweep);
  return run_census<RotorCensusPolicy, 4>(policy, Omega, starts, settings, threads);
}

std::vector<SpeedCensus> rotor_censuses(const RotorParams& rotor, const ControllerGains& gains,
                                        const std::vector<double>& omegas,
                                        const std::vector<std::vector<CensusStart>>& extra, const SweepSettings& sweep,
                                        const CensusSettings& settings, int threads,
                                        const std::function<void(int done, int total)>& progress) {
  const std::vector<CensusStart> sampled = sampled_starts(settings);
  const int count = static_cast<int>(omegas.size());
  std::vector<SpeedCensus> censuses(count);
  std::mutex progress_mutex;
  int done = 0;
  auto one = [&](int i, int inner) {
    std::vector<CensusStart> starts;
    if (i < static_cast<int>(extra.size())) starts = extra[i];
    starts.insert(starts.end(), sampled.begin(), sampled.end());
    censuses[i] = rotor_census(rotor, gains, omegas[i], starts, sweep, settings, inner);
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress(++done, count);
    }
  };
  if (count >= threads)
    parallel_for(count, threads, [&](int i) { one(i, 1); });
  else
    for (int i = 0; i < count; ++i) one(i, threads);
  return censuses;
}

namespace {

constexpr std::uint64_t census_tag = 0x31534e43U;  // "CNS1"

void write_state(ByteWriter& w, const State& s) {
  for (int i = 0; i < 4; ++i) w.f64(s[i]);
}
State read_state(ByteReader& r) {
  State s;
  for (int i = 0; i < 4; ++i) s[i] = r.f64();
  return s;
}
void write_states(ByteWriter& w, const std::vector<State>& states) {
  w.u64(states.size());
  for (const State& s : states) write_state(w, s);
}
std::vector<State> read_states(ByteReader& r) {
  std::vector<State> states(r.count());
  for (State& s : states) s = read_state(r);
  return states;
}

}  // namespace

std::string encode_census(const SpeedCensus& c) {
  ByteWriter w;
  w.u64(census_tag);
  w.f64(c.Omega);
  w.i64(c.sampled);
  w.i64(c.stats.steps);
  w.i64(c.stats.rejected);
  w.i64(c.stats.rhs_evaluations);
  w.i64(c.stats.events);
  w.i64(c.stats.event_polish_steps);
  w.u64(c.attractors.size());
  for (const CensusAttractor& a : c.attractors) {
    w.i64(a.id);
    w.response(a.response);
    write_states(w, a.orbit);
    w.u64(a.multipliers.size());
    for (const auto& m : a.multipliers) w.f64(m.real()), w.f64(m.imag());
    write_states(w, a.cloud);
    w.f64(a.max_radius);
    w.f64(a.contact_fraction);
    w.f64(a.lyapunov);
    w.f64(a.first_struck_tau);
    w.u64(a.starts.size());
    for (int s : a.starts) w.i64(s);
    w.i64(a.sampled_hits);
  }
  w.u64(c.starts.size());
  for (std::size_t i = 0; i < c.starts.size(); ++i) {
    write_state(w, c.starts[i].state);
    w.text(c.starts[i].origin);
    w.u64(c.starts[i].sampled ? 1 : 0);
    const CensusStartResult& r = c.results[i];
    w.i64(r.attractor);
    w.u64(r.captured ? 1 : 0);
    w.i64(r.periods);
    w.f64(r.struck_tau);
  }
  return w.take();
}

SpeedCensus decode_census(const std::string& bytes) {
  ByteReader r(bytes, "attractor census");
  if (r.u64() != census_tag) r.fail("wrong tag");
  SpeedCensus c;
  c.Omega = r.f64();
  c.sampled = static_cast<int>(r.i64());
  c.stats.steps = r.i64();
  c.stats.rejected = r.i64();
  c.stats.rhs_evaluations = r.i64();
  c.stats.events = r.i64();
  c.stats.event_polish_steps = r.i64();
  c.attractors.resize(r.count());
  for (CensusAttractor& a : c.attractors) {
    a.id = static_cast<int>(r.i64());
    a.response = r.response();
    a.orbit = read_states(r);
    a.multipliers.resize(r.count());
    for (auto& m : a.multipliers) {
      const double re = r.f64();
      m = {re, r.f64()};
    }
    a.cloud = read_states(r);
    a.max_radius = r.f64();
    a.contact_fraction = r.f64();
    a.lyapunov = r.f64();
    a.first_struck_tau = r.f64();
    a.starts.resize(r.count());
    for (int& s : a.starts) s = static_cast<int>(r.i64());
    a.sampled_hits = static_cast<int>(r.i64());
  }
  const std::uint64_t starts = r.count();
  c.starts.resize(starts);
  c.results.resize(starts);
  for (std::size_t i = 0; i < starts; ++i) {
    c.starts[i].state = read_state(r);
    c.starts[i].origin = r.text();
    c.starts[i].sampled = r.u64() == 1;
    CensusStartResult& s = c.results[i];
    s.attractor = static_cast<int>(r.i64());
    if (s.attractor < 0 || s.attractor >= static_cast<int>(c.attractors.size())) r.fail("attractor index out of range");
    s.captured = r.u64() == 1;
    s.periods = r.i64();
    s.struck_tau = r.f64();
  }
  if (!r.done()) r.fail("trailing bytes");
  for (CensusAttractor& a : c.attractors) a.basin = wilson_interval(a.sampled_hits, c.sampled);
  return c;
}

bool safe_attractor(const CensusAttractor& attractor, const SafetyLimits& limits) {
  return !attractor.absorbing() && attractor.max_radius <= limits.radius_limit &&
         attractor.contact_fraction <= limits.contact_limit;
}

BasinInterval unsafe_fraction(const SpeedCensus& census, const SafetyLimits& limits) {
  int unsafe = 0;
  for (const CensusAttractor& a : census.attractors)
    if (!safe_attractor(a, limits)) unsafe += a.sampled_hits;
  return wilson_interval(unsafe, census.sampled);
}

EnvelopeVerdict envelope_verdict(const SpeedCensus& census, const SafetyLimits& limits) {
  bool any_safe = false, any_unsafe = false;
  for (const CensusAttractor& a : census.attractors) {
    if (a.starts.empty()) continue;
    (safe_attractor(a, limits) ? any_safe : any_unsafe) = true;
  }
  if (!any_safe) return EnvelopeVerdict::no_safe_attractor;
  return any_unsafe ? EnvelopeVerdict::safe_if_reached : EnvelopeVerdict::safe;
}

std::string to_string(EnvelopeVerdict verdict) {
  switch (verdict) {
    case EnvelopeVerdict::safe: return "safe";
    case EnvelopeVerdict::safe_if_reached: return "safe-if-reached";
    case EnvelopeVerdict::no_safe_attractor: return "no-safe-attractor";
  }
  return "?";
}

}  // namespace whirl
