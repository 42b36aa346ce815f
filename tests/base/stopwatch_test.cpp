#include "base/stopwatch.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace whirl {
namespace {

// A sleep lasts at least as long as asked, so these lower bounds hold on any machine; no upper bound is
// asserted (a loaded machine may take longer).
TEST(Stopwatch, CountsAtLeastTheTimeThatPassed) {
  const Stopwatch watch;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_GE(watch.seconds(), 0.020);
}

TEST(Stopwatch, LapRestartsTheCount) {
  Stopwatch watch;
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const double first = watch.lap();
  EXPECT_GE(first, 0.030);
  // Right after a lap the count starts again from zero: it is below the lap that just took 30 ms.
  EXPECT_LT(watch.seconds(), first);
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_GE(watch.lap(), 0.010);
}

}  // namespace
}  // namespace whirl
