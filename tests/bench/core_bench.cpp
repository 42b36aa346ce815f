// Simulation-core benchmarks (issue: the simulation core; the analysis issue's sweep target):
// the cost of one right-hand side, steps and evaluations per forcing period, and wall time per speed for
// PD at Ω = 0.35 (contact-free) and Ω = 0.45 (intermittent contact), transient + 256 section points,
// for the adaptive Dormand–Prince driver and the fixed-step RK4 baseline (800 steps per period, 1,000
// transient + 200 section periods, located contact events).
#include <benchmark/benchmark.h>

#include "analysis/sweep.hpp"
#include "integrate/stroboscope.hpp"
#include "model/rhs.hpp"
#include "model/rotor_system.hpp"

namespace whirl {
namespace {

void BM_RightHandSide(benchmark::State& state) {
  const RotorParams rotor;
  const ControllerGains tvs{ControllerKind::tvs, 0.0, 1.8, 0.05, 0.045};
  const RotorSystem system(rotor, tvs, 0.45);
  State s(0.45, -0.2, 0.1, 0.2);
  const auto mode = system.mode_at(0.0, s);
  double tau = 0.0;
  for (auto _ : state) {
    const State ds = system.derivative(tau, s, mode);
    benchmark::DoNotOptimize(ds);
    tau += 1e-3;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RightHandSide);

void BM_Jacobian(benchmark::State& state) {
  const RotorParams rotor;
  const ControllerGains pd;
  const RotorSystem system(rotor, pd, 0.45);
  State s(0.45, -0.2, 0.1, 0.2);
  const auto mode = system.mode_at(0.0, s);
  for (auto _ : state) benchmark::DoNotOptimize(system.jacobian(0.3, s, mode));
}
BENCHMARK(BM_Jacobian);

// One speed as the paper's sweep runs it: transient from rest, then 256 section points.
void run_speed(benchmark::State& state, double Omega, Method method) {
  const RotorParams rotor;
  const ControllerGains pd;
  SimulationSettings settings;
  settings.section_points = 256;
  settings.samples_per_period = 0;
  settings.solver.method = method;
  if (method == Method::rk4) {
    settings.transient_periods = 1000;
    settings.settle_tol = 0.0;  // the baseline runs its whole transient
    settings.section_points = 200;
  }
  OrbitRun run;
  for (auto _ : state) {
    run = run_orbit(rotor, pd, Omega, settings);
    benchmark::DoNotOptimize(run.section.data());
  }
  const double periods = run.transient_periods + static_cast<double>(run.section.size());
  state.counters["periods"] = periods;
  state.counters["steps_per_period"] = run.stats.steps / periods;
  state.counters["rhs_per_period"] = run.stats.rhs_evaluations / periods;
  state.counters["events"] = static_cast<double>(run.stats.events);
  state.counters["rhs_total"] = static_cast<double>(run.stats.rhs_evaluations);
}

void BM_Speed_Dopri5_Omega035(benchmark::State& s) { run_speed(s, 0.35, Method::dopri5); }
void BM_Speed_Dopri5_Omega045(benchmark::State& s) { run_speed(s, 0.45, Method::dopri5); }
void BM_Speed_Rk4Baseline_Omega035(benchmark::State& s) { run_speed(s, 0.35, Method::rk4); }
void BM_Speed_Rk4Baseline_Omega045(benchmark::State& s) { run_speed(s, 0.45, Method::rk4); }
BENCHMARK(BM_Speed_Dopri5_Omega035)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Speed_Dopri5_Omega045)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Speed_Rk4Baseline_Omega035)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Speed_Rk4Baseline_Omega045)->Unit(benchmark::kMillisecond);

// One speed with classification (Newton shooting, Lyapunov when needed), as a sweep point costs.
void BM_AnalyseSpeed(benchmark::State& state) {
  const double Omega = state.range(0) / 1000.0;
  SweepSettings settings;
  settings.simulation.section_points = 128;
  SpeedResult result;
  for (auto _ : state) {
    result = analyse_speed(RotorParams{}, ControllerGains{}, Omega, State::Zero(), settings);
    benchmark::DoNotOptimize(result.section.data());
  }
  state.counters["rhs_total"] = static_cast<double>(result.stats.rhs_evaluations);
  state.SetLabel(result.classification.response.label());
}
BENCHMARK(BM_AnalyseSpeed)->Arg(350)->Arg(420)->Arg(440)->Arg(475)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace whirl

BENCHMARK_MAIN();
