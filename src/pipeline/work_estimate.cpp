#include "pipeline/work_estimate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "analysis/runup.hpp"
#include "study/run_settings.hpp"

namespace whirl {

namespace {

constexpr double state_bytes = 4 * sizeof(double);

double weight(double omega) { return std::max(1.0, 1.0 / omega); }

// The stepper's cost model (work_estimate.hpp, docs/numerics.md "Work estimate"): accepted and rejected steps
// per forcing period near Ω = 1 at the reference tolerance, and the cost of a right-hand-side evaluation
// with contact events.
constexpr double reference_tolerance = 1e-9;
constexpr double dopri5_steps_per_period = 93.0;
constexpr double dop853_steps_per_period = 16.0;
constexpr double seconds_per_evaluation = 0.24e-6;

double evaluations_per_period(const SolverSettings& solver) {
  const double tighter = reference_tolerance / solver.rtol;
  switch (solver.method) {
    case Method::rk4: return 4.0 * solver.steps_per_period;
    case Method::dopri5: return 6.0 * dopri5_steps_per_period * std::pow(tighter, 1.0 / 5.0);
    case Method::dop853: break;
  }
  return 12.0 * dop853_steps_per_period * std::pow(tighter, 1.0 / 8.0);
}

// One speed run to its transient cap and then `recorded` periods.
void add_speed(WorkEstimate& e, const Study& study, double omega, int recorded, bool series) {
  const double periods = static_cast<double>(study.simulation.transient_periods) + recorded;
  e.periods += periods;
  e.work += periods * weight(omega);
  e.bytes += recorded * state_bytes;
  if (series) e.bytes += static_cast<double>(recorded) * study.simulation.samples_per_period * (state_bytes + 8);
}

// A stage of the report: what `e` gained since `before`, at the study's cost per period.
void close_stage(WorkEstimate& e, const WorkEstimate& before, const std::string& name, const Study& study) {
  const double work = e.work - before.work;
  if (work <= 0.0) return;
  e.stages.push_back({name, e.periods - before.periods, work * seconds_per_period(study.simulation.solver)});
}

// A ramp from `from` to `to` at `rate`: the settle at `from`, the ramp's periods, and `branch_speeds` steady
// states to compare it with.
void add_ramp(WorkEstimate& e, const Study& study, double from, double to, double rate, int branch_speeds,
              int samples_per_period) {
  add_speed(e, study, from, study.sweep.section_points, false);
  const double periods = ramp_periods(from, to, rate);
  e.periods += periods;
  e.work += periods * weight(std::min(from, to));
  e.bytes += periods * samples_per_period * (state_bytes + 8);
  for (int i = 0; i < branch_speeds; ++i) add_speed(e, study, std::min(from, to), study.sweep.section_points, false);
}

// A map's rows and speeds; no rows for a map that does not parse (refused later, with its own message).
std::pair<int, std::vector<double>> map_grid(const Study& study, const MapRequest& map) {
  std::string error;
  const std::size_t eq = map.param.find('=');
  if (eq == std::string::npos) return {0, {}};
  const std::optional<GridRange> rows = parse_grid_range(map.param.substr(eq + 1), "--param", 10000, error);
  if (!rows) return {0, {}};
  if (map.omega.empty()) return {rows->count, study.sweep.omegas()};
  const std::optional<GridRange> speeds = parse_omega_range(map.omega, error);
  if (!speeds) return {0, {}};
  return {rows->count, speeds->values()};
}

void add_bisection(WorkEstimate& e, const Study& study, const std::vector<double>& omegas, int chains) {
  if (omegas.size() < 2) return;
  const double spacing = (omegas.back() - omegas.front()) / static_cast<double>(omegas.size() - 1);
  const double steps = std::max(0.0, std::ceil(std::log2(spacing / study.sweep.onset_tol)));
  for (int c = 0; c < chains; ++c)
    for (int i = 0; i < static_cast<int>(steps); ++i)
      add_speed(e, study, omegas.front(), study.sweep.section_points, false);
}

// The memory this process may use: the machine's RAM, or less under an address-space limit (ulimit -v,
// RLIMIT_AS), which is what a failed allocation would hit first. 0: unknown.
double usable_memory(std::string& what) {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
  double memory = pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
  what = "this machine's";
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const double as = static_cast<double>(limit.rlim_cur);
    if (memory <= 0.0 || as < memory) memory = as, what = "this process's address-space limit (RLIMIT_AS) of";
  }
  return memory;
}

std::string human(double v, const char* unit) {
  char out[64];
  if (v >= 1e12)
    std::snprintf(out, sizeof out, "%.3g T%s", v / 1e12, unit);
  else if (v >= 1e9)
    std::snprintf(out, sizeof out, "%.3g G%s", v / 1e9, unit);
  else if (v >= 1e6)
    std::snprintf(out, sizeof out, "%.3g M%s", v / 1e6, unit);
  else
    std::snprintf(out, sizeof out, "%.3g %s", v, unit);
  return out;
}

std::string duration(double seconds) {
  char out[64];
  if (seconds >= 86400 * 365)
    std::snprintf(out, sizeof out, "%.3g years", seconds / (86400 * 365));
  else if (seconds >= 86400)
    std::snprintf(out, sizeof out, "%.3g days", seconds / 86400);
  else if (seconds >= 3600)
    std::snprintf(out, sizeof out, "%.3g hours", seconds / 3600);
  else
    std::snprintf(out, sizeof out, "%.3g s", seconds);
  return out;
}

}  // namespace

double seconds_per_period(const SolverSettings& solver) {
  return evaluations_per_period(solver) * seconds_per_evaluation;
}

WorkEstimate estimate_sweep(const Study& study, const std::vector<double>& omegas, int chains) {
  WorkEstimate e;
  for (int c = 0; c < chains; ++c)
    for (double omega : omegas) add_speed(e, study, omega, study.sweep.section_points, false);
  add_bisection(e, study, omegas, chains);
  e.core_seconds = e.work * seconds_per_period(study.simulation.solver);
  return e;
}

WorkEstimate estimate_report(const Study& study) {
  const std::vector<double> omegas = study.sweep.omegas();
  const int controllers = static_cast<int>(study.controllers.size());
  WorkEstimate e = estimate_sweep(study, omegas, controllers * static_cast<int>(study.sweep.directions.size()));
  e.stages.push_back({"sweeps", e.periods, e.core_seconds});
  WorkEstimate before = e;
  const int detail = std::max(study.simulation.section_points, study.detail.spectrum_periods);
  for (int c = 0; c < controllers; ++c) {
    for (double omega : study.detail.speeds) add_speed(e, study, omega, detail, true);
    if (study.figures.wants(FigureKind::cascade))
      for (int i = 0; i < study.figures.cascade_speeds; ++i) add_speed(e, study, omegas.front(), 64, true);
  }
  close_stage(e, before, "details and cascade", study);
  before = e;
  // The Mathieu chart: one period of the linearized system (4 states and their 4 × 4 variations) per cell.
  for (int c = 0; c < controllers; ++c) {
    const double cells = static_cast<double>(study.stability.mathieu_omega_count) * study.stability.mathieu_P2_count;
    e.periods += cells;
    e.work += cells * 5.0 * weight(study.sweep.from);
  }
  close_stage(e, before, "Mathieu chart", study);
  before = e;
  // The maps: every row a sweep over the map's speeds in its directions.
  for (const MapRequest& map : study.maps) {
    const auto [rows, speeds] = map_grid(study, map);
    if (rows == 0) continue;
    const int directions = static_cast<int>(map.directions.value_or(study.sweep.directions).size());
    const WorkEstimate row = estimate_sweep(study, speeds, directions);
    e.periods += rows * row.periods, e.work += rows * row.work, e.bytes += rows * row.bytes;
  }
  close_stage(e, before, "maps", study);
  before = e;
  // The attractor census: every start at every census speed runs to its transient cap, per controller.
  if (study.attractors.enabled)
    for (int c = 0; c < controllers; ++c)
      for (double omega : study.attractors.speeds)
        for (int start = 0; start < study.attractors.census.starts + 2; ++start)
          add_speed(e, study, omega, study.sweep.section_points, false);
  close_stage(e, before, "attractor census", study);
  before = e;
  for (const RunupSpec& r : study.runups)
    for (double rate : r.rates) add_ramp(e, study, r.from, r.to, rate, r.branch_speeds, r.samples_per_period);
  close_stage(e, before, "run-ups", study);
  before = e;
  if (study.drop) {
    // The settle before the drop, then tau + duration of τ at the spin (forcing periods of 2π/Ω).
    add_speed(e, study, study.drop->omega, study.sweep.section_points, false);
    const double periods = (study.drop->tau + study.drop->duration) * study.drop->omega / (2.0 * std::numbers::pi);
    e.periods += periods;
    e.work += periods * weight(study.drop->omega);
  }
  close_stage(e, before, "drop", study);
  e.core_seconds = e.work * seconds_per_period(study.simulation.solver);
  return e;
}

WorkEstimate estimate_orbit(const Study& study, double omega) {
  WorkEstimate e;
  add_speed(e, study, omega, study.simulation.section_points, true);
  e.core_seconds = e.work * seconds_per_period(study.simulation.solver);
  return e;
}

void refuse_unbounded(const WorkEstimate& e, const Study& study, int threads) {
  const double wall = e.core_seconds / std::max(1, threads);
  std::string whose;
  const double memory = usable_memory(whose);
  const std::string what = "this run's worst-case estimate is " + human(e.periods, "") + " forcing periods (" +
                           duration(wall) + " on " + std::to_string(std::max(1, threads)) + " cores) and " +
                           human(e.bytes, "B") + " of results";
  if (wall > max_wall_seconds)
    throw StudyError(study.path.string(), "",
                     what + "; whirl refuses runs over " + duration(max_wall_seconds) +
                         " (fewer sweep speeds, section points or transient periods, or a looser tolerance)");
  if (memory > 0 && e.bytes > memory / 2)
    throw StudyError(
        study.path.string(), "",
        what + "; more than half of " + whose + " " + human(memory, "B") + " (fewer sweep speeds or section points)");
}

}  // namespace whirl
