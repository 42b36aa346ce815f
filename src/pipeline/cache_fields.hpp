// Every field of every input struct a cached result depends on, named, in declaration order: the cache key
// is built from these visitors (pipeline/cache.cpp) and the key test perturbs each field they visit, one at a
// time. Each visitor checks its struct's field count at compile time, so a field added to a parameter or
// settings struct fails the build here until it is visited — and thereby enters the key.
#pragma once

#include <cstddef>
#include <type_traits>

#include "analysis/attractor_census.hpp"
#include "analysis/drop.hpp"
#include "analysis/runup.hpp"
#include "analysis/sweep.hpp"
#include "model/params.hpp"

namespace whirl {

namespace cache_fields_detail {

// Converts to any member type, so `T{AnyField{}, …}` compiles for as many initialisers as T has fields.
struct AnyField {
  template <class T>
  operator T() const;  // declared only: used in unevaluated contexts
};

template <class T, class... Fields>
constexpr std::size_t count_fields() {
  if constexpr (requires { T{Fields{}..., AnyField{}}; })
    return count_fields<T, Fields..., AnyField>();
  else
    return sizeof...(Fields);
}

}  // namespace cache_fields_detail

// The number of fields of an aggregate (its direct members; a nested struct counts once).
template <class T>
inline constexpr std::size_t field_count = cache_fields_detail::count_fields<T>();

// `Visit` is called as visit(name, field) with field a (const) reference to the member; a nested struct is
// handed over whole, to be visited with its own for_each_field. `S` is the struct, const or not.
template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, Saturation>
void for_each_field(S& s, Visit&& visit) {
  static_assert(field_count<Saturation> == 2, "a new Saturation field must be visited (and so keyed) here");
  visit("enabled", s.enabled);
  visit("i_max", s.i_max);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, RotorParams>
void for_each_field(S& r, Visit&& visit) {
  static_assert(field_count<RotorParams> == 7, "a new RotorParams field must be visited (and so keyed) here");
  visit("U", r.U);
  visit("Kc", r.Kc);
  visit("mu", r.mu);
  visit("clearance", r.clearance);
  visit("alpha", r.alpha);
  visit("W", r.W);
  visit("saturation", r.saturation);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, ControllerGains>
void for_each_field(S& g, Visit&& visit) {
  static_assert(field_count<ControllerGains> == 5, "a new ControllerGains field must be visited (and so keyed) here");
  visit("kind", g.kind);
  visit("p", g.p);
  visit("P1", g.P1);
  visit("P2", g.P2);
  visit("d", g.d);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, SolverSettings>
void for_each_field(S& s, Visit&& visit) {
  static_assert(field_count<SolverSettings> == 7, "a new SolverSettings field must be visited (and so keyed) here");
  visit("method", s.method);
  visit("rtol", s.rtol);
  visit("atol", s.atol);
  visit("steps_per_period", s.steps_per_period);
  visit("max_step_periods", s.max_step_periods);
  visit("locate_events", s.locate_events);
  visit("step_budget", s.step_budget);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, SimulationSettings>
void for_each_field(S& s, Visit&& visit) {
  static_assert(field_count<SimulationSettings> == 9,
                "a new SimulationSettings field must be visited (and so keyed) here");
  visit("initial_state", s.initial_state);
  visit("section_phase", s.section_phase);
  visit("transient_periods", s.transient_periods);
  visit("min_transient_periods", s.min_transient_periods);
  visit("settle_tol", s.settle_tol);
  visit("settle_cloud_tol", s.settle_cloud_tol);
  visit("section_points", s.section_points);
  visit("samples_per_period", s.samples_per_period);
  visit("solver", s.solver);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, ShootingSettings>
void for_each_field(S& s, Visit&& visit) {
  static_assert(field_count<ShootingSettings> == 3, "a new ShootingSettings field must be visited (and so keyed) here");
  visit("residual_tol", s.residual_tol);
  visit("max_iterations", s.max_iterations);
  visit("max_step", s.max_step);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, LyapunovSettings>
void for_each_field(S& s, Visit&& visit) {
  static_assert(field_count<LyapunovSettings> == 4, "a new LyapunovSettings field must be visited (and so keyed) here");
  visit("periods", s.periods);
  visit("discard_periods", s.discard_periods);
  visit("separation", s.separation);
  visit("max_periods", s.max_periods);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, ClassifySettings>
void for_each_field(S& s, Visit&& visit) {
  static_assert(field_count<ClassifySettings> == 6, "a new ClassifySettings field must be visited (and so keyed) here");
  visit("candidate_tol", s.candidate_tol);
  visit("loose_candidate_tol", s.loose_candidate_tol);
  visit("max_period", s.max_period);
  visit("chaos_threshold", s.chaos_threshold);
  visit("shooting", s.shooting);
  visit("lyapunov", s.lyapunov);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, SweepSettings>
void for_each_field(S& s, Visit&& visit) {
  static_assert(field_count<SweepSettings> == 6, "a new SweepSettings field must be visited (and so keyed) here");
  visit("simulation", s.simulation);
  visit("classify", s.classify);
  visit("start", s.start);
  visit("keep_series", s.keep_series);
  visit("continue_periodic", s.continue_periodic);
  visit("continuation_pairs", s.continuation_pairs);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, RunupSettings>
void for_each_field(S& s, Visit&& visit) {
  static_assert(field_count<RunupSettings> == 6, "a new RunupSettings field must be visited (and so keyed) here");
  visit("sweep", s.sweep);
  visit("samples_per_period", s.samples_per_period);
  visit("branch_speeds", s.branch_speeds);
  visit("branch_tolerance", s.branch_tolerance);
  visit("keep_history", s.keep_history);
  visit("spectrogram", s.spectrogram);
}

template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, DropSettings>
void for_each_field(S& s, Visit&& visit) {
  static_assert(field_count<DropSettings> == 9, "a new DropSettings field must be visited (and so keyed) here");
  visit("sweep", s.sweep);
  visit("Omega", s.Omega);
  visit("tau_drop", s.tau_drop);
  visit("duration", s.duration);
  visit("supply", s.supply);
  visit("deceleration", s.deceleration);
  visit("samples_per_period", s.samples_per_period);
  visit("settle_fraction", s.settle_fraction);
  visit("keep_history", s.keep_history);
}

// A struct that has a for_each_field visitor (the recursion's test for "visit my fields too").
template <class S, class Visit>
requires std::is_same_v<std::remove_const_t<S>, CensusSettings>
void for_each_field(S& c, Visit&& visit) {
  static_assert(field_count<CensusSettings> == 9, "a new CensusSettings field must be visited (and so keyed) here");
  visit("starts", c.starts);
  visit("position_radius", c.position_radius);
  visit("velocity_bound", c.velocity_bound);
  visit("match_tol", c.match_tol);
  visit("capture_radius", c.capture_radius);
  visit("capture_periods", c.capture_periods);
  visit("cell_size", c.cell_size);
  visit("cloud_match", c.cloud_match);
  visit("branch_tol", c.branch_tol);
}

template <class T>
concept visited_struct = requires(T& t) {
  for_each_field(t, [](const char*, auto&) {});
};

}  // namespace whirl
