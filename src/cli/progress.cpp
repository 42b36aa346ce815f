#include <unistd.h>

#include <cstdio>

#include "cli/commands.hpp"

namespace whirl::cli {

ProgressLine::ProgressLine(std::string label) : label_(std::move(label)), enabled_(isatty(STDERR_FILENO) != 0) {}

ProgressLine::~ProgressLine() {
  if (enabled_ && last_print_ >= 0.0) std::fputc('\n', stderr);
}

void ProgressLine::update(int done, int total, const std::string& stage) {
  if (!enabled_) return;
  const double t = clock_.seconds();
  if (stage != stage_) {  // a new stage restarts the rate
    stage_ = stage;
    start_ = t;
  }
  if (done < total && t - last_print_ < 0.2) return;  // a few refreshes a second
  last_print_ = t;
  const double elapsed = t - start_;
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const double eta = rate > 0.0 ? (total - done) / rate : 0.0;
  std::fprintf(stderr, "\r%s%s%s: %d/%d, %.1f/s, ETA %.0f s   ", label_.c_str(), stage.empty() ? "" : " ",
               stage.c_str(), done, total, rate, eta);
  std::fflush(stderr);
}

}  // namespace whirl::cli
