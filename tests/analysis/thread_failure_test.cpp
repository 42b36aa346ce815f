// Fault injection: a system that refuses new threads (in a forked child, an address-space limit too small for
// another thread's stack) still finishes the Mathieu chart, a parallel_for and a WorkQueue, on the threads it
// has and with the same numbers, instead of aborting on an uncaught std::system_error.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <system_error>
#include <thread>

#include "analysis/mathieu.hpp"
#include "analysis/parallel.hpp"

namespace whirl {
namespace {

// Leaves `headroom` bytes of address space above what the process maps now (a thread's stack needs 8 MiB).
void limit_address_space(long headroom) {
  std::ifstream statm("/proc/self/statm");
  long pages = 0;
  statm >> pages;
  const rlim_t limit = static_cast<rlim_t>(pages * ::sysconf(_SC_PAGESIZE) + headroom);
  const rlimit r{limit, limit};
  ::setrlimit(RLIMIT_AS, &r);
}

bool threads_refused() {
  try {
    std::thread t([] {});
    t.join();
  } catch (const std::system_error&) {
    return true;
  }
  return false;
}

// Runs `body` in a child whose new threads are refused; its exit status (3: the limit did not refuse threads).
template <class Body>
int in_child_without_threads(Body body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    limit_address_space(2L << 20);
    if (!threads_refused()) ::_exit(3);
    ::_exit(body() ? 0 : 1);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

RotorParams rotor() {
  RotorParams r;
  r.alpha = 0.15;
  return r;
}

TEST(ThreadFailure, MathieuChartIsComputedOnTheThreadsThereAre) {
  const ControllerGains g{ControllerKind::tvs, 0.0, 1.80, 0.05, 0.045};
  const StabilityChart expected = stability_chart(rotor(), g, {0.8, 1.0, 1.2, 1.4}, {0.0, 0.05, 0.1}, 1);
  const int status = in_child_without_threads([&] {
    const StabilityChart got = stability_chart(rotor(), g, {0.8, 1.0, 1.2, 1.4}, {0.0, 0.05, 0.1}, 4);
    return got.max_abs == expected.max_abs;
  });
  if (status == 3) GTEST_SKIP() << "this system made a thread under the address-space limit";
  EXPECT_EQ(status, 0) << "128 + signal: the child aborted (an uncaught std::system_error)";
}

TEST(ThreadFailure, ParallelForAndTheWorkQueueRunEveryTask) {
  const int status = in_child_without_threads([] {
    std::atomic<int> sum{0};
    parallel_for(100, 8, [&](int i) { sum += i; });
    WorkQueue queue;
    std::atomic<int> ran{0};
    for (int i = 0; i < 10; ++i) queue.submit([&] { ++ran; });
    queue.run(8);
    return sum == 4950 && ran == 10;
  });
  if (status == 3) GTEST_SKIP() << "this system made a thread under the address-space limit";
  EXPECT_EQ(status, 0);
}

}  // namespace
}  // namespace whirl
