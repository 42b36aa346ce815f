// Prints the work estimate of `whirl report STUDY` (pipeline/work_estimate.hpp), stage by stage, as
// "stage<TAB>periods<TAB>core_seconds" lines and a "total" line: tests/bench/estimate_bench.sh sets it beside
// the measured time of the report.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "pipeline/work_estimate.hpp"
#include "study/study.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: estimate_bench STUDY.toml [--set KEY=VALUE …]\n");
    return 2;
  }
  std::vector<std::string> overrides;
  for (int i = 2; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--set") overrides.emplace_back(argv[i + 1]);
  try {
    const whirl::Study study = whirl::load_study(argv[1], overrides);
    const whirl::WorkEstimate e = whirl::estimate_report(study);
    for (const whirl::StageEstimate& s : e.stages)
      std::printf("%s\t%.6g\t%.6g\n", s.stage.c_str(), s.periods, s.core_seconds);
    std::printf("total\t%.6g\t%.6g\n", e.periods, e.core_seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
