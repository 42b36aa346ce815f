// Wall time of a stage, for the seconds a report or a run records about itself (never for a result).
#pragma once

#include <chrono>

namespace whirl {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}

  // Seconds since construction or the last lap().
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  // seconds(), and the next stage starts now.
  double lap() {
    const Clock::time_point now = Clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return s;
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace whirl
