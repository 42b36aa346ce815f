// The sweep engine's performance target, measured in one run: the paper's two sweeps (PD and TVS, 1,000
// speeds Ω 0.1…2.0, upward continuation, every period confirmed by Newton shooting) against two baselines
// timed in the same process:
//  - the peer: the same continuation done as a user would with Boost.odeint — runge_kutta_fehlberg78,
//    tolerance 1e-9, 1,200 periods per speed from the previous speed's state, no event location (a
//    strike restarts from rest, as whirl does);
//  - the naive fixed-step RK4 with located contact events, 800 steps per period, 1,000 transient + 200
//    section periods, from rest.
// Both baselines run on every 10th (odeint) or 25th (RK4) speed, one thread, and are scaled to the 2 × 1,000
// speeds. After the benchmarks the program prints whirl's speed-up over each.
//
//   build/tests/bench/sweep_bench [--benchmark_filter=…]
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>

#ifdef WHIRL_HAVE_ODEINT
#include <boost/numeric/odeint.hpp>
#endif

#include "analysis/sweep.hpp"
#include "integrate/stroboscope.hpp"
#include "model/rhs.hpp"
#include "model/rotor_system.hpp"

namespace whirl {
namespace {

std::vector<double> paper_speeds() {
  std::vector<double> omegas;
  for (int i = 0; i < 1000; ++i) omegas.push_back(0.1 + 1.9 * i / 999.0);
  return omegas;
}

const ControllerGains tvs_gains{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045};

// Seconds for both sweeps (scaled to 2,000 speeds for the baselines), by benchmark name, for the summary.
std::map<std::string, double>& seconds_for_both_sweeps() {
  static std::map<std::string, double> seconds;
  return seconds;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Arguments: threads, and the stepper (0: dopri5, 1: dop853), both at the study's tolerance 1e-9.
void BM_PaperSweepsBothControllers(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const Method method = state.range(1) == 1 ? Method::dop853 : Method::dopri5;
  SweepSettings settings;
  settings.simulation.section_points = 128;
  settings.simulation.settle_cloud_tol = 1e-3;  // as reports/paper.toml
  settings.simulation.solver.method = method;
  const std::vector<ChainSpec> chains{{"pd", ControllerGains{}, Direction::up, paper_speeds()},
                                      {"tvs", tvs_gains, Direction::up, paper_speeds()}};
  std::vector<ChainResult> results;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    results = run_sweeps(RotorParams{}, chains, settings, threads);
    seconds = seconds_since(start);
  }
  IntegrationStats total;
  double transient = 0.0, periods = 0.0;  // integrated forcing periods of the runs (not shooting's)
  for (const ChainResult& c : results)
    for (const SpeedResult& s : c.speeds) {
      total += s.stats;
      transient += s.transient_periods;
      periods += s.transient_periods + static_cast<double>(s.section.size());
    }
  state.counters["rhs_evaluations"] = static_cast<double>(total.rhs_evaluations);
  state.counters["steps"] = static_cast<double>(total.steps);
  state.counters["events"] = static_cast<double>(total.events);
  state.counters["mean_transient_periods"] = transient / 2000.0;
  state.counters["rhs_per_period"] = static_cast<double>(total.rhs_evaluations) / periods;
  state.counters["pd_seconds"] = results[0].seconds;
  state.counters["tvs_seconds"] = results[1].seconds;
  seconds_for_both_sweeps()[std::string("whirl ") + to_string(method) + ", " + std::to_string(threads) + " thread(s)"] =
      seconds;
}
BENCHMARK(BM_PaperSweepsBothControllers)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

#ifdef WHIRL_HAVE_ODEINT
// The user's script: the physical right-hand side (branch read off the state), no events.
using PeerState = std::array<double, 4>;

struct PeerSystem {
  const RotorParams& rotor;
  const ControllerGains& gains;
  double Omega;
  std::int64_t* evaluations;
  void operator()(const PeerState& s, PeerState& ds, double tau) const {
    ++*evaluations;
    const State d = derivative(rotor, gains, Omega, tau, State(s[0], s[1], s[2], s[3]));
    for (int i = 0; i < 4; ++i) ds[i] = d[i];
  }
};

struct Struck {};

// Every 10th speed of both sweeps, 1,200 periods each from the previous speed's end state.
void BM_PeerOdeintRkf78(benchmark::State& state) {
  namespace odeint = boost::numeric::odeint;
  constexpr int periods_per_speed = 1200;
  constexpr int stride = 10;
  const std::vector<double> omegas = paper_speeds();
  std::int64_t evaluations = 0;
  int speeds = 0, struck = 0;
  double seconds = 0.0;
  const RotorParams rotor;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    evaluations = 0;
    speeds = struck = 0;
    for (const ControllerGains& gains : {ControllerGains{}, tvs_gains}) {
      PeerState x{0.0, 0.0, 0.0, 0.0};
      for (std::size_t i = 0; i < omegas.size(); i += stride) {
        const double Omega = omegas[i];
        const double period = 2.0 * std::numbers::pi / Omega;
        PeerSystem system{rotor, gains, Omega, &evaluations};
        auto stepper = odeint::make_controlled(1e-9, 1e-9, odeint::runge_kutta_fehlberg78<PeerState>());
        auto on_pole_face = [](const PeerState& s, double) {
          if (!(std::abs(s[0]) < pole_face_limit && std::abs(s[1]) < pole_face_limit)) throw Struck{};
        };
        try {
          for (int k = 0; k < periods_per_speed; ++k)
            odeint::integrate_adaptive(stepper, system, x, k * period, (k + 1) * period, period / 100.0, on_pole_face);
        } catch (const Struck&) {
          x = {0.0, 0.0, 0.0, 0.0};
          ++struck;
        } catch (const odeint::step_adjustment_error&) {
          x = {0.0, 0.0, 0.0, 0.0};
          ++struck;
        }
        ++speeds;
      }
    }
    seconds = seconds_since(start);
  }
  state.counters["speeds_timed"] = speeds;
  state.counters["struck"] = struck;
  state.counters["rhs_per_period"] = static_cast<double>(evaluations) / (speeds * double(periods_per_speed));
  state.counters["seconds_per_speed"] = seconds / speeds;
  seconds_for_both_sweeps()["peer: odeint RKF78, tol 1e-9, 1,200 periods"] = seconds / speeds * 2000.0;
}
BENCHMARK(BM_PeerOdeintRkf78)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
#endif

// The baseline on every 25th speed of both sweeps, scaled to 2 × 1,000 speeds.
void BM_BaselineRk4FixedStep(benchmark::State& state) {
  SimulationSettings settings;
  settings.solver.method = Method::rk4;
  settings.solver.steps_per_period = 800;
  settings.transient_periods = 1000;
  settings.min_transient_periods = 1000;  // the baseline runs its whole transient
  settings.section_points = 200;
  settings.samples_per_period = 0;
  const std::vector<double> omegas = paper_speeds();
  double rhs = 0.0, seconds = 0.0;
  int speeds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    rhs = 0.0;
    speeds = 0;
    for (const ControllerGains& gains : {ControllerGains{}, tvs_gains})
      for (std::size_t i = 0; i < omegas.size(); i += 25) {
        const OrbitRun run = run_orbit(RotorParams{}, gains, omegas[i], settings);
        rhs += static_cast<double>(run.stats.rhs_evaluations);
        ++speeds;
      }
    seconds = seconds_since(start);
  }
  state.counters["speeds_timed"] = speeds;
  state.counters["rhs_per_speed"] = rhs / speeds;
  state.counters["seconds_per_speed"] = seconds / speeds;
  seconds_for_both_sweeps()["baseline: RK4 fixed step, 1,000 + 200 periods"] = seconds / speeds * 2000.0;
}
BENCHMARK(BM_BaselineRk4FixedStep)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// whirl's best time against each baseline, all measured in this run; then each whirl configuration's
// speed-up over the two baselines (the default stepper is dop853).
void print_speedups() {
  const auto& seconds = seconds_for_both_sweeps();
  double best = 0.0;
  std::string best_name;
  for (const auto& [name, s] : seconds)
    if (name.rfind("whirl", 0) == 0 && (best == 0.0 || s < best)) best = s, best_name = name;
  if (best == 0.0) return;
  std::printf("\nBoth paper sweeps (2 x 1,000 speeds), seconds and whirl's speed-up (%s: %.2f s):\n", best_name.c_str(),
              best);
  for (const auto& [name, s] : seconds)
    std::printf("  %-48s %8.2f s   whirl is %6.1fx faster\n", name.c_str(), s, s / best);
  std::printf("\nSpeed-up of each whirl configuration over the baselines:\n");
  for (const auto& [name, s] : seconds) {
    if (name.rfind("whirl", 0) != 0) continue;
    std::printf("  %-32s", name.c_str());
    for (const auto& [baseline, b] : seconds)
      if (baseline.rfind("whirl", 0) != 0)
        std::printf("   %6.1fx over %s", b / s, baseline.substr(0, baseline.find(':')).c_str());
    std::printf("\n");
  }
}

}  // namespace
}  // namespace whirl

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  whirl::print_speedups();
  return 0;
}
