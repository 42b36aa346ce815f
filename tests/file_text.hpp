// Shared by the tests that check what whirl wrote: a file's bytes as a string (empty if it is missing).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace whirl_test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace whirl_test
