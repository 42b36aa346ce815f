// The attractor census's cost per speed on the paper's gains (reports/paper.toml's settings: 1,000-period
// transient cap, the cloud settle test, 256 section points): 64 Halton starts at a speed where the safe orbit
// coexists with strikes (PD, Ω = 1.9), a quasi-periodic one (PD, 0.44), a period-5 one (PD, 0.475) and TVS's
// partly reachable band (1.2), against the naive census — every start simulated and classified as a sweep speed
// is (analyse_speed), which is what the captures save. Counters: starts captured early, periods per start.
//   build/tests/bench/census_bench [--benchmark_filter=…]
#include <benchmark/benchmark.h>

#include "analysis/attractor_census.hpp"
#include "analysis/sweep.hpp"

namespace {

using namespace whirl;

struct Case {
  ControllerKind kind;
  double Omega;
};
constexpr Case cases[] = {
    {ControllerKind::pd, 1.9}, {ControllerKind::pd, 0.44}, {ControllerKind::pd, 0.475}, {ControllerKind::tvs, 1.2}};

SweepSettings paper_settings() {
  SweepSettings sweep;
  sweep.simulation.transient_periods = 1000;
  sweep.simulation.settle_cloud_tol = 1e-3;
  sweep.simulation.section_points = 256;
  return sweep;
}

ControllerGains gains_of(ControllerKind kind) {
  ControllerGains gains;  // the defaults are the paper study's calibrated gains
  gains.kind = kind;
  return gains;
}

void BM_Census(benchmark::State& state) {
  const Case c = cases[state.range(0)];
  CensusSettings settings;
  const auto starts = sampled_starts(settings);
  const SweepSettings sweep = paper_settings();
  long periods = 0, captured = 0, runs = 0;
  for (auto _ : state) {
    const SpeedCensus census = rotor_census(RotorParams{}, gains_of(c.kind), c.Omega, starts, sweep, settings, 1);
    for (const CensusStartResult& r : census.results) periods += r.periods, captured += r.captured;
    runs += static_cast<long>(census.results.size());
    benchmark::DoNotOptimize(census.attractors.size());
  }
  state.SetLabel((c.kind == ControllerKind::pd ? "pd " : "tvs ") + std::to_string(c.Omega));
  state.counters["captured"] = static_cast<double>(captured) / static_cast<double>(runs);
  state.counters["periods_per_start"] = static_cast<double>(periods) / static_cast<double>(runs);
}
BENCHMARK(BM_Census)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_NaiveCensus(benchmark::State& state) {
  const Case c = cases[state.range(0)];
  CensusSettings settings;
  const auto starts = sampled_starts(settings);
  const SweepSettings sweep = paper_settings();
  for (auto _ : state)
    for (const CensusStart& s : starts)
      benchmark::DoNotOptimize(analyse_speed(RotorParams{}, gains_of(c.kind), c.Omega, s.state, sweep).max_radius);
  state.SetLabel((c.kind == ControllerKind::pd ? "pd " : "tvs ") + std::to_string(c.Omega));
}
BENCHMARK(BM_NaiveCensus)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
