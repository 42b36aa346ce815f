// Simulation-core benchmarks (issue: the simulation core; the sweep engine's cheaper step):
// the cost of one right-hand side, steps and evaluations per forcing period, and wall time per speed for
// PD at Ω = 0.35 (contact-free) and Ω = 0.45 (intermittent contact), transient + 256 section points,
// for the adaptive Dormand–Prince pairs (5(4) and 8(5,3)) and the fixed-step RK4 baseline (800 steps per
// period, 1,000 transient + 200 section periods, located contact events). Each speed run also reports
// the stepper's overhead: its time per step over (stages per step × the bare right-hand side), the bare
// cost measured in the same benchmark on the same system, interleaved with the runs (the target: ≤ 1.5),
// and for reference the same over right-hand-side calls chained one on the next.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <numbers>

#include "analysis/sweep.hpp"
#include "integrate/dop853.hpp"
#include "integrate/dopri5.hpp"
#include "integrate/rk4.hpp"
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

// CPU time of this thread: the ratios below compare two loops on a machine that other jobs share, and
// wall time would charge either loop for the time it was not running.
double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The bare right-hand side as a caller outside an integrator pays it (forcing sin/cos included): PD at Ω on
// states that change from call to call — 256 points (8 kB, in L1) of a whirl of radius 0.3–0.6 about the
// centre, two fifths of them in contact, each on its own branch. A constant state would let the compiler
// hoist the inlined force out of the loop and leave little but the sin/cos to time.
class BareRightHandSide {
 public:
  explicit BareRightHandSide(double Omega) : system_(RotorParams{}, ControllerGains{}, Omega) {
    for (int i = 0; i < count; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / count, r = 0.45 + 0.15 * std::sin(3.0 * angle);
      states_[i] = State(r * std::cos(angle), r * std::sin(angle), -0.3 * std::sin(angle), 0.3 * std::cos(angle));
      modes_[i] = system_.mode_at(0.0, states_[i]);
    }
  }
  // Seconds for `evaluations` calls.
  double seconds(std::int64_t evaluations) const {
    State sum = State::Zero();
    double tau = 0.0;
    const double start = thread_seconds();
    for (std::int64_t i = 0; i < evaluations; ++i) {
      const int j = static_cast<int>(i & (count - 1));
      sum += system_.derivative(tau, states_[j], modes_[j]);
      tau += 1e-3;
    }
    const double elapsed = thread_seconds() - start;
    benchmark::DoNotOptimize(sum);
    return elapsed;
  }
  // The same calls as a chain, each input waiting on the call before (an Euler step of 1e-4 from each of the
  // 256 states in turn, 256 calls long): what a call costs when nothing overlaps it, as inside a
  // Runge–Kutta step, where every stage waits on the one before. For reference next to seconds(), which is
  // the yardstick of the overhead target.
  double chained_seconds(std::int64_t evaluations) const {
    State x = states_[0], sum = State::Zero();
    RotorSystem::Mode mode = modes_[0];
    double tau = 0.0;
    const double start = thread_seconds();
    for (std::int64_t i = 0; i < evaluations; ++i) {
      if ((i & (count - 1)) == 0) {
        const int j = static_cast<int>((i / count) & (count - 1));
        sum += x;
        x = states_[j];
        mode = modes_[j];
      }
      x += 1e-4 * system_.derivative(tau, x, mode);
      tau += 1e-3;
    }
    const double elapsed = thread_seconds() - start;
    sum += x;
    benchmark::DoNotOptimize(sum);
    return elapsed;
  }

 private:
  static constexpr int count = 256;
  RotorSystem system_;
  std::array<State, count> states_;
  std::array<RotorSystem::Mode, count> modes_;
};

int stages_per_step(Method method) {
  switch (method) {
    case Method::dopri5: return Dopri5<RotorSystem>::stages_per_step;
    case Method::dop853: return Dop853<RotorSystem>::stages_per_step;
    case Method::rk4: return Rk4<RotorSystem>::stages_per_step;
  }
  return 0;
}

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
  // The bare cost is measured after every run, for as many evaluations as the run made: run and baseline
  // see the same machine load, so their ratio holds on a busy machine too.
  const BareRightHandSide bare(Omega);
  OrbitRun run;
  double seconds = 0.0, bare_seconds = 0.0, chained_seconds = 0.0;
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    const double start = thread_seconds();
    run = run_orbit(rotor, pd, Omega, settings);
    seconds += thread_seconds() - start;
    benchmark::DoNotOptimize(run.section.data());
    state.PauseTiming();
    bare_seconds += bare.seconds(run.stats.rhs_evaluations);
    chained_seconds += bare.chained_seconds(run.stats.rhs_evaluations);
    evaluations += run.stats.rhs_evaluations;
    state.ResumeTiming();
  }
  const double periods = run.transient_periods + static_cast<double>(run.section.size());
  const double steps = static_cast<double>(run.stats.steps) * static_cast<double>(state.iterations());
  const double bare_ns = bare_seconds * 1e9 / static_cast<double>(evaluations);
  state.counters["periods"] = periods;
  state.counters["steps_per_period"] = run.stats.steps / periods;
  state.counters["rejected_per_period"] = run.stats.rejected / periods;
  state.counters["rhs_per_period"] = run.stats.rhs_evaluations / periods;
  state.counters["events"] = static_cast<double>(run.stats.events);
  state.counters["polish_per_event"] =
      run.stats.events > 0 ? static_cast<double>(run.stats.event_polish_steps) / run.stats.events : 0.0;
  state.counters["rhs_total"] = static_cast<double>(run.stats.rhs_evaluations);
  state.counters["ns_per_step"] = seconds * 1e9 / steps;
  state.counters["bare_rhs_ns"] = bare_ns;
  // Time per accepted step over the stages it needs at the bare cost; and time over the bare cost of the
  // evaluations actually made (rejected steps, event landings and dense-output stages included).
  state.counters["overhead"] = seconds * 1e9 / steps / (stages_per_step(method) * bare_ns);
  state.counters["overhead_per_rhs"] = seconds / bare_seconds;
  // The same over chained calls (see BareRightHandSide::chained_seconds): what the stepper adds to a chain of
  // right-hand sides that could not overlap anyway.
  state.counters["chained_rhs_ns"] = chained_seconds * 1e9 / static_cast<double>(evaluations);
  state.counters["overhead_per_chained_rhs"] = seconds / chained_seconds;
}

void BM_Speed_Dopri5_Omega035(benchmark::State& s) { run_speed(s, 0.35, Method::dopri5); }
void BM_Speed_Dopri5_Omega045(benchmark::State& s) { run_speed(s, 0.45, Method::dopri5); }
void BM_Speed_Dop853_Omega035(benchmark::State& s) { run_speed(s, 0.35, Method::dop853); }
void BM_Speed_Dop853_Omega045(benchmark::State& s) { run_speed(s, 0.45, Method::dop853); }
void BM_Speed_Rk4Baseline_Omega035(benchmark::State& s) { run_speed(s, 0.35, Method::rk4); }
void BM_Speed_Rk4Baseline_Omega045(benchmark::State& s) { run_speed(s, 0.45, Method::rk4); }
BENCHMARK(BM_Speed_Dopri5_Omega035)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Speed_Dopri5_Omega045)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Speed_Dop853_Omega035)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Speed_Dop853_Omega045)->Unit(benchmark::kMillisecond);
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
