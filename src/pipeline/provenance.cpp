#include "pipeline/provenance.hpp"

#include <sys/utsname.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <thread>

#ifndef WHIRL_VERSION
#define WHIRL_VERSION "unknown"
#endif
#ifndef WHIRL_GIT_COMMIT
#define WHIRL_GIT_COMMIT "unknown"
#endif
#ifndef WHIRL_SOURCE_DIR
#define WHIRL_SOURCE_DIR "."
#endif

namespace whirl {

namespace {

// The source tree's commit at run time (it may have moved since configuration), else the configured one.
std::string git_commit() {
  const std::string command = std::string("git -C '") + WHIRL_SOURCE_DIR + "' rev-parse --short=12 HEAD 2>/dev/null";
  if (FILE* pipe = popen(command.c_str(), "r")) {
    std::array<char, 64> buffer{};
    std::string out;
    while (fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
    const int status = pclose(pipe);
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    if (status == 0 && !out.empty()) return out;
  }
  return WHIRL_GIT_COMMIT;
}

}  // namespace

Provenance current_provenance(int threads) {
  Provenance p;
  p.version = WHIRL_VERSION;
  p.commit = git_commit();
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  p.date = date;
  utsname name{};
  if (uname(&name) == 0)
    p.machine = std::string(name.nodename) + " (" + name.sysname + " " + name.machine + ", " +
                std::to_string(std::thread::hardware_concurrency()) + " cores)";
  p.threads = threads;
  return p;
}

}  // namespace whirl
