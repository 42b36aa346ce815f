// Run independent tasks on up to `threads` workers. Each task writes only its own result slot, so what is
// computed never depends on the thread count or on which worker ran a task.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

namespace whirl {

// Tasks 0 … count−1.
template <class Task>
void parallel_for(int count, int threads, Task&& task) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&]() {
    for (int i = next++; i < count; i = next++) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  const int workers = std::max(1, std::min(threads, count));
  std::vector<std::thread> pool;
  // A system that cannot make another thread (limits, memory) runs the tasks on those it made: the results
  // do not depend on the number of workers.
  for (int w = 1; w < workers; ++w) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break;
    }
  }
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

// A queue of tasks that may submit further tasks (a sweep chain hands the work that does not feed its next
// speed to whichever worker is free). run() works on the queue with `threads` workers, the caller among
// them, until it is empty and no task is running; it rethrows the first task's exception.
class WorkQueue {
 public:
  void submit(std::function<void()> task) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tasks_.push_back(std::move(task));
    }
    ready_.notify_one();
  }

  void run(int threads) {
    std::vector<std::thread> pool;
    for (int w = 1; w < std::max(1, threads); ++w) {
      try {
        pool.emplace_back([this] { work(); });
      } catch (const std::system_error&) {
        break;  // fewer workers, the same results
      }
    }
    work();
    for (auto& t : pool) t.join();
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  void work() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      ready_.wait(lock, [this] { return !tasks_.empty() || running_ == 0; });
      if (tasks_.empty()) break;  // nothing queued and nothing running that could queue more
      std::function<void()> task = std::move(tasks_.front());
      tasks_.pop_front();
      ++running_;
      lock.unlock();
      try {
        task();
      } catch (...) {
        std::lock_guard<std::mutex> failure_lock(failure_mutex_);
        if (!failure_) failure_ = std::current_exception();
      }
      lock.lock();
      --running_;
      if (running_ == 0 && tasks_.empty()) ready_.notify_all();
    }
    ready_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> tasks_;
  int running_ = 0;
  std::mutex failure_mutex_;
  std::exception_ptr failure_;
};

// A task on a WorkQueue whose submitter needs its result: whichever comes first runs it — a free worker, or
// the submitter in wait() — so a wait never deadlocks and costs nothing on one thread. The submitter does
// other work between submit and wait (a sweep chain shoots its next speed while a worker confirms this one).
template <class Result>
class Pending {
 public:
  Pending(WorkQueue& queue, std::function<Result()> task) : state_(std::make_shared<Shared>()) {
    state_->task = std::move(task);
    queue.submit([state = state_] { run(*state); });
  }
  Pending(const Pending&) = delete;
  Pending& operator=(const Pending&) = delete;
  // Not waited for (the submitter threw): a task no worker has started never runs; one that has is awaited,
  // since it refers to the submitter's data.
  ~Pending() {
    if (state_->claimed.exchange(true)) finished();
  }

  Result wait() {
    run(*state_);
    finished();
    if (state_->failure) std::rethrow_exception(state_->failure);
    return std::move(*state_->result);
  }

 private:
  struct Shared {
    std::function<Result()> task;
    std::atomic<bool> claimed{false};
    std::mutex mutex;
    std::condition_variable done_signal;
    bool done = false;
    std::optional<Result> result;
    std::exception_ptr failure;
  };

  static void run(Shared& shared) {
    if (shared.claimed.exchange(true)) return;
    std::optional<Result> result;
    std::exception_ptr failure;
    try {
      result.emplace(shared.task());
    } catch (...) {
      failure = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(shared.mutex);
      shared.result = std::move(result);
      shared.failure = failure;
      shared.done = true;
    }
    shared.done_signal.notify_all();
  }

  void finished() {
    std::unique_lock<std::mutex> lock(state_->mutex);
    state_->done_signal.wait(lock, [this] { return state_->done; });
  }

  std::shared_ptr<Shared> state_;
};

}  // namespace whirl
