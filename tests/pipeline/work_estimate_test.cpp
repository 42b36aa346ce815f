// The work estimate's refusal, at its limits (src/pipeline/work_estimate.hpp): a run whose worst case needs
// more than max_wall_seconds on the cores it has, or more than half the usable memory, is refused as bad
// input (StudyError, exit status 2) before anything runs; exactly the limit is allowed. These run in
// milliseconds, so a refusal that stopped refusing fails here at once rather than by a run's timeout.
#include "pipeline/work_estimate.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "study/study_error.hpp"

namespace whirl {
namespace {

const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";

WorkEstimate needing(double core_seconds) {
  WorkEstimate e;
  e.periods = core_seconds / seconds_per_period(SolverSettings{});
  e.work = e.periods;
  e.core_seconds = core_seconds;
  return e;
}

TEST(WorkEstimate, AWallTimeOfADayIsAllowedAndTheLeastMoreIsRefused) {
  const Study study = load_study(quick);
  EXPECT_EQ(max_wall_seconds, 86400.0);
  for (int threads : {1, 2, 8}) {
    const double limit = max_wall_seconds * threads;  // core seconds that take exactly a day on `threads`
    EXPECT_NO_THROW(refuse_unbounded(needing(limit), study, threads)) << threads;
    EXPECT_NO_THROW(refuse_unbounded(needing(0.99 * limit), study, threads)) << threads;
    EXPECT_THROW(refuse_unbounded(needing(std::nextafter(limit, 2.0 * limit)), study, threads), StudyError) << threads;
    EXPECT_THROW(refuse_unbounded(needing(1.01 * limit), study, threads), StudyError) << threads;
  }
  // The cores it has: a day and a half of core time is allowed on two cores, refused on one.
  EXPECT_NO_THROW(refuse_unbounded(needing(1.5 * max_wall_seconds), study, 2));
  EXPECT_THROW(refuse_unbounded(needing(1.5 * max_wall_seconds), study, 1), StudyError);
  EXPECT_THROW(refuse_unbounded(needing(1.5 * max_wall_seconds), study, 0), StudyError);  // 0 threads counts as one
}

TEST(WorkEstimate, TheRefusalNamesTheStudyAndItsEstimate) {
  const Study study = load_study(quick);
  try {
    refuse_unbounded(needing(3.0 * max_wall_seconds), study, 1);
    FAIL() << "three days on one core were not refused";
  } catch (const StudyError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("quick.toml"), std::string::npos) << what;
    EXPECT_NE(what.find("3 days on 1 cores"), std::string::npos) << what;
    EXPECT_NE(what.find("whirl refuses runs over"), std::string::npos) << what;
  }
}

TEST(WorkEstimate, ResultsOverHalfTheMemoryAreRefused) {
  const Study study = load_study(quick);
  WorkEstimate e = needing(1.0);
  e.bytes = 1e30;  // more than any machine's memory
  EXPECT_THROW(refuse_unbounded(e, study, 1), StudyError);
  e.bytes = 1e6;  // a megabyte fits anywhere
  EXPECT_NO_THROW(refuse_unbounded(e, study, 1));
}

TEST(WorkEstimate, TheQuickStudyIsAllowedAndAMillionPeriodSweepIsRefused) {
  const Study study = load_study(quick);
  EXPECT_NO_THROW(refuse_unbounded(estimate_report(study), study, 1));
  const Study huge = load_study(quick, {"sweep.count=100000", "simulation.transient_periods=1000000"});
  const WorkEstimate e = estimate_report(huge);
  EXPECT_GT(e.core_seconds, 100.0 * max_wall_seconds);
  EXPECT_THROW(refuse_unbounded(e, huge, 2), StudyError);
}

}  // namespace
}  // namespace whirl
