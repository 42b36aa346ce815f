#include "analysis/parallel.hpp"

#include <atomic>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace whirl {
namespace {

// On one thread the only worker is the submitter itself: wait() runs the queued task inline.
TEST(Pending, OnOneThreadTheSubmitterRunsItsOwnTask) {
  WorkQueue queue;
  int result = 0;
  std::thread::id ran_on;
  queue.submit([&]() {
    Pending<int> pending(queue, [&]() {
      ran_on = std::this_thread::get_id();
      return 6 * 7;
    });
    result = pending.wait();
    EXPECT_EQ(ran_on, std::this_thread::get_id());
  });
  queue.run(1);
  EXPECT_EQ(result, 42);
}

// With a free worker the task runs there while the submitter goes on; the submitter gets its result.
TEST(Pending, AFreeWorkerRunsTheTaskWhileTheSubmitterWorks) {
  WorkQueue queue;
  std::atomic<bool> started{false};
  bool elsewhere = false;
  int result = 0;
  queue.submit([&]() {
    const auto submitter = std::this_thread::get_id();
    Pending<int> pending(queue, [&]() {
      started = true;
      elsewhere = std::this_thread::get_id() != submitter;
      return 7;
    });
    while (!started) std::this_thread::yield();  // only another worker can start it now
    result = pending.wait();
  });
  queue.run(2);
  EXPECT_TRUE(elsewhere);
  EXPECT_EQ(result, 7);
}

TEST(Pending, WaitRethrowsTheTasksException) {
  WorkQueue queue;
  bool caught = false;
  queue.submit([&]() {
    Pending<int> pending(queue, []() -> int { throw std::runtime_error("bad speed"); });
    try {
      pending.wait();
    } catch (const std::runtime_error& e) {
      caught = std::string(e.what()) == "bad speed";
    }
  });
  queue.run(2);
  EXPECT_TRUE(caught);
}

// A pending task its submitter abandons before a worker took it never runs (it would use the submitter's
// destroyed data).
TEST(Pending, AnAbandonedTaskNoWorkerStartedNeverRuns) {
  WorkQueue queue;
  bool ran = false;
  queue.submit([&]() {
    Pending<int> pending(queue, [&]() {
      ran = true;
      return 1;
    });
  });
  queue.run(1);
  EXPECT_FALSE(ran);
}

}  // namespace
}  // namespace whirl
