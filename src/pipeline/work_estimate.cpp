#include "pipeline/work_estimate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace whirl {

namespace {

constexpr double state_bytes = 4 * sizeof(double);

double weight(double omega) { return std::max(1.0, 1.0 / omega); }

// DOPRI5 takes steps ∝ tolerance^(-1/5): relative to the 1e-9 the cost per period was measured at. RK4 takes
// simulation.steps_per_period fixed steps of 4 evaluations each, against DOPRI5's about 35 steps (accepted
// and rejected) of 6 evaluations per forcing period at 1e-9 (whirl orbit reports/quick.toml --controller pd
// --omega 0.4 --set simulation.tolerance=1e-9: 2405 + 635 steps over 55 + 32 periods).
constexpr double dopri5_evaluations_per_period = 35.0 * 6.0;
double tolerance_factor(const Study& study) {
  if (study.simulation.solver.method == Method::rk4)
    return 4.0 * study.simulation.solver.steps_per_period / dopri5_evaluations_per_period;
  return std::pow(1e-9 / study.simulation.solver.rtol, 0.2);
}

// One speed run to its transient cap and then `recorded` periods.
void add_speed(WorkEstimate& e, const Study& study, double omega, int recorded, bool series) {
  const double periods = static_cast<double>(study.simulation.transient_periods) + recorded;
  e.periods += periods;
  e.work += periods * weight(omega);
  e.bytes += recorded * state_bytes;
  if (series) e.bytes += static_cast<double>(recorded) * study.simulation.samples_per_period * (state_bytes + 8);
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

WorkEstimate estimate_sweep(const Study& study, const std::vector<double>& omegas, int chains) {
  WorkEstimate e;
  for (int c = 0; c < chains; ++c)
    for (double omega : omegas) add_speed(e, study, omega, study.sweep.section_points, false);
  add_bisection(e, study, omegas, chains);
  e.core_seconds = e.work * seconds_per_period * tolerance_factor(study);
  return e;
}

WorkEstimate estimate_report(const Study& study) {
  const std::vector<double> omegas = study.sweep.omegas();
  const int controllers = static_cast<int>(study.controllers.size());
  WorkEstimate e = estimate_sweep(study, omegas, controllers * static_cast<int>(study.sweep.directions.size()));
  const int detail = std::max(study.simulation.section_points, study.detail.spectrum_periods);
  for (int c = 0; c < controllers; ++c) {
    for (double omega : study.detail.speeds) add_speed(e, study, omega, detail, true);
    if (study.figures.wants(FigureKind::cascade))
      for (int i = 0; i < study.figures.cascade_speeds; ++i) add_speed(e, study, omegas.front(), 64, true);
    // The Mathieu chart: one period of the linearized system (4 states and their 4 × 4 variations) per cell.
    const double cells = static_cast<double>(study.stability.mathieu_omega_count) * study.stability.mathieu_P2_count;
    e.periods += cells;
    e.work += cells * 5.0 * weight(study.sweep.from);
  }
  // The attractor census: every start at every census speed runs to its transient cap, per controller.
  if (study.attractors.enabled)
    for (int c = 0; c < controllers; ++c)
      for (double omega : study.attractors.speeds)
        for (int start = 0; start < study.attractors.census.starts + 2; ++start)
          add_speed(e, study, omega, study.sweep.section_points, false);
  e.core_seconds = e.work * seconds_per_period * tolerance_factor(study);
  return e;
}

WorkEstimate estimate_orbit(const Study& study, double omega) {
  WorkEstimate e;
  add_speed(e, study, omega, study.simulation.section_points, true);
  e.core_seconds = e.work * seconds_per_period * tolerance_factor(study);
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
