// Where a report came from: whirl's version and commit, the date, the machine, threads, time per stage.
#pragma once

#include <map>
#include <string>

namespace whirl {

struct Provenance {
  std::string version;  // whirl's version
  std::string commit;   // git commit of the source tree, or "unknown"
  std::string date;     // UTC, ISO 8601
  std::string machine;  // host name, architecture, cores
  int threads = 1;
  std::map<std::string, double> seconds;  // wall time per stage
};

// Fills version, commit, date and machine now.
Provenance current_provenance(int threads);

}  // namespace whirl
