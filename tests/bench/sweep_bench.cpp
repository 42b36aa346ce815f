// The analysis issue's performance target, measured in one run: the paper's two sweeps (PD and TVS, 1,000
// speeds Ω 0.1…2.0, upward continuation, transient + 128 section points converged to ~1e-8, every period
// confirmed by Newton shooting) on all cores, against the naive baseline — fixed-step RK4 with located
// contact events, 800 steps per period, 1,000 transient + 200 section periods, one thread — timed on
// every 25th speed and scaled to 1,000 (running it whole takes minutes).
//
//   build/tests/bench/sweep_bench [--benchmark_filter=…]
#include <benchmark/benchmark.h>

#include <thread>

#include "analysis/sweep.hpp"
#include "integrate/stroboscope.hpp"

namespace whirl {
namespace {

std::vector<double> paper_speeds() {
  std::vector<double> omegas;
  for (int i = 0; i < 1000; ++i) omegas.push_back(0.1 + 1.9 * i / 999.0);
  return omegas;
}

const ControllerGains tvs_gains{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045};

void BM_PaperSweepsBothControllers(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  SweepSettings settings;
  settings.simulation.section_points = 128;
  const std::vector<ChainSpec> chains{{"pd", ControllerGains{}, Direction::up, paper_speeds()},
                                      {"tvs", tvs_gains, Direction::up, paper_speeds()}};
  std::vector<ChainResult> results;
  for (auto _ : state) results = run_sweeps(RotorParams{}, chains, settings, threads);
  IntegrationStats total;
  double transient = 0.0;
  for (const ChainResult& c : results)
    for (const SpeedResult& s : c.speeds) {
      total += s.stats;
      transient += s.transient_periods;
    }
  state.counters["rhs_evaluations"] = static_cast<double>(total.rhs_evaluations);
  state.counters["steps"] = static_cast<double>(total.steps);
  state.counters["events"] = static_cast<double>(total.events);
  state.counters["mean_transient_periods"] = transient / 2000.0;
  state.counters["pd_seconds"] = results[0].seconds;
  state.counters["tvs_seconds"] = results[1].seconds;
}
BENCHMARK(BM_PaperSweepsBothControllers)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// The baseline on every 25th speed of both sweeps; "seconds_for_both_sweeps" scales it to 2 × 1,000 speeds.
void BM_BaselineRk4FixedStep(benchmark::State& state) {
  SimulationSettings settings;
  settings.solver.method = Method::rk4;
  settings.solver.steps_per_period = 800;
  settings.transient_periods = 1000;
  settings.min_transient_periods = 1000;  // the baseline runs its whole transient
  settings.section_points = 200;
  settings.samples_per_period = 0;
  const std::vector<double> omegas = paper_speeds();
  double rhs = 0.0;
  int speeds = 0;
  for (auto _ : state) {
    rhs = 0.0;
    speeds = 0;
    for (const ControllerGains& gains : {ControllerGains{}, tvs_gains})
      for (std::size_t i = 0; i < omegas.size(); i += 25) {
        const OrbitRun run = run_orbit(RotorParams{}, gains, omegas[i], settings);
        rhs += static_cast<double>(run.stats.rhs_evaluations);
        ++speeds;
      }
  }
  state.counters["speeds_timed"] = speeds;
  state.counters["rhs_per_speed"] = rhs / speeds;
  state.counters["seconds_per_speed"] = benchmark::Counter(speeds, benchmark::Counter::kIsIterationInvariantRate |
                                                                       benchmark::Counter::kInvert);
}
BENCHMARK(BM_BaselineRk4FixedStep)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace whirl

BENCHMARK_MAIN();
