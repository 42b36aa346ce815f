// Shared by the end-to-end CLI tests: run a shell command that starts the whirl binary, capture its exit
// status, standard output and error, and time it.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../file_text.hpp"

namespace whirl_test {

struct Invocation {
  int status;  // the exit status; -1 when the shell did not exit normally
  std::string out, err;
  double seconds;
};

// Runs `command` (a shell command line) with its output captured in temporary files named after `stem` and
// this process, removed afterwards.
inline Invocation run_captured(const std::string& command, const std::string& stem) {
  namespace fs = std::filesystem;
  const fs::path capture = fs::temp_directory_path() / (stem + "-" + std::to_string(getpid()));
  const auto start = std::chrono::steady_clock::now();
  const std::string line = command + " >" + capture.string() + ".out 2>" + capture.string() + ".err";
  const int raw = std::system(line.c_str());
  Invocation run{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(capture.string() + ".out"),
                 slurp(capture.string() + ".err"),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  fs::remove(capture.string() + ".out");
  fs::remove(capture.string() + ".err");
  return run;
}

}  // namespace whirl_test
