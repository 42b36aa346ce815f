// The stability pass's cost on a study (default reports/paper.toml): for each controller, the pass as the
// report runs it (pseudo-arclength, analysis/stability.cpp) against natural continuation in Ω with the
// same start, end and crossing tolerance (continue_period_one + branch_bifurcations, the pass before the
// arc). Prints right-hand-side evaluations, seconds and the first bifurcation of each, one run.
//   build/tests/bench/stability_bench [STUDY.toml]
#include <chrono>
#include <cstdio>

#include "analysis/onset.hpp"
#include "analysis/stability.hpp"
#include "pipeline/runs.hpp"
#include "study/run_settings.hpp"
#include "study/study.hpp"

int main(int argc, char** argv) {
  using namespace whirl;
  using Clock = std::chrono::steady_clock;
  const Study study = load_study(argc > 1 ? argv[1] : WHIRL_SOURCE_DIR "/reports/paper.toml");
  RunOptions options;
  options.threads = 2;
  options.cache_directory = std::filesystem::temp_directory_path() / "whirl-stability-bench-cache";
  const StudyResults results = run_study(study, options);
  const StabilitySettings settings = stability_settings(study);
  std::printf("%-8s %-8s %12s %9s %12s %s\n", "", "pass", "rhs", "seconds", "first Ω", "bifurcations");
  for (const ControllerResults& r : results.controllers) {
    const ChainResult* chain = r.main_chain();
    if (!chain) continue;
    const auto t0 = Clock::now();
    const StabilityPass arc = stability_pass(study.rotor, r.spec.gains, *chain, settings);
    const double arc_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!arc.ran) continue;
    const SpeedResult* start = nullptr;
    for (const SpeedResult& s : chain->speeds)
      if (s.Omega == arc.start_Omega) start = &s;
    const auto t1 = Clock::now();
    PeriodOneBranch natural =
        continue_period_one(study.rotor, r.spec.gains, arc.start_Omega, start->classification.orbit.points.front(),
                            arc.end_Omega, settings.continuation);
    IntegrationStats stats = natural.stats;
    const auto found =
        branch_bifurcations(study.rotor, r.spec.gains, natural, settings.continuation, settings.crossing, stats);
    const double natural_seconds = std::chrono::duration<double>(Clock::now() - t1).count();
    std::printf("%-8s %-8s %12lld %9.4f %12.7f %zu\n", r.spec.name.c_str(), "natural",
                static_cast<long long>(stats.rhs_evaluations), natural_seconds,
                found.empty() ? 0.0 : found.front().Omega, found.size());
    std::printf("%-8s %-8s %12lld %9.4f %12.7f %zu\n", r.spec.name.c_str(), "arc",
                static_cast<long long>(arc.stats.rhs_evaluations), arc_seconds,
                arc.bifurcations.empty() ? 0.0 : arc.bifurcations.front().Omega, arc.bifurcations.size());
  }
}
