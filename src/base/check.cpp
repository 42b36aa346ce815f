#include "base/check.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace whirl {

void assertion_failed(const char* condition, std::string_view message, const char* file, int line) {
  const std::string text(message);
  std::fprintf(stderr, "whirl: internal error at %s:%d: %s (%s)\n", file, line, text.c_str(), condition);
  std::fflush(stderr);
  std::abort();
}

}  // namespace whirl
