// The run-up's performance target: one ramp over Ω 0.1 → 2.0 at dΩ/dτ = 1e-4 (19,000 τ, 3,175 forcing
// periods) in at most 1 s on one core. Measured with the settle at Ω = 0.1 excluded (it is one `whirl orbit`):
//  - Contact-free: TVS (P1 = 1.80, P2 = 0.05, d = 0.045) with U = 0.02, the whole ramp;
//  - With contact: the paper's rotor (U = 0.2, Kc = 0.2), TVS and PD, which touch the auxiliary bearing and
//    strike the stator on the way (at Ω ≈ 0.74 and 0.56): the ramp up to the strike.
// History rows (16 per forcing period) are kept, as `whirl runup --format csv` keeps them.
//
//   build/tests/bench/runup_bench
#include <benchmark/benchmark.h>

#include "analysis/runup.hpp"

namespace whirl {
namespace {

const ControllerGains tvs_gains{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045};
const ControllerGains pd_gains{ControllerKind::pd, 1.255, 1.80, 0.05, 0.045};

void ramp(benchmark::State& state, const RotorParams& rotor, const ControllerGains& gains) {
  RunupSettings settings;
  const SpeedResult settled = settle_at(rotor, gains, 0.1, settings.sweep);
  RampOutcome last;
  for (auto _ : state) {
    last = run_ramp(rotor, gains, 0.1, 2.0, 1e-4, settled.final_state, 0.0, settings);
    benchmark::DoNotOptimize(last.max_radius);
  }
  state.counters["tau"] = last.end_tau;
  state.counters["steps"] = static_cast<double>(last.stats.steps);
  state.counters["rhs"] = static_cast<double>(last.stats.rhs_evaluations);
  state.counters["rows"] = static_cast<double>(last.history.size());
  state.counters["strike_omega"] = last.strike_Omega;
}

void BM_RunupContactFree(benchmark::State& state) {
  RotorParams rotor;
  rotor.U = 0.02;
  ramp(state, rotor, tvs_gains);
}
void BM_RunupPaperTvs(benchmark::State& state) { ramp(state, RotorParams{}, tvs_gains); }
void BM_RunupPaperPd(benchmark::State& state) { ramp(state, RotorParams{}, pd_gains); }

BENCHMARK(BM_RunupContactFree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunupPaperTvs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunupPaperPd)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace whirl

BENCHMARK_MAIN();
