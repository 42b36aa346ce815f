#include "render/output_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace whirl {
namespace {

namespace fs = std::filesystem;

TEST(OutputFile, WritesEveryByteInLargeAndSmallPieces) {
  const fs::path p = fs::temp_directory_path() / ("whirl-output-" + std::to_string(getpid()));
  std::string expected;
  OutputFile out(p);
  for (int i = 0; i < 2000; ++i) {
    const std::string piece = std::to_string(i) + (i % 97 == 0 ? std::string(100000, 'x') : std::string(",")) + "\n";
    out.append(piece);
    expected += piece;
  }
  out.close();
  std::ifstream in(p, std::ios::binary);
  std::ostringstream back;
  back << in.rdbuf();
  EXPECT_EQ(back.str(), expected);
  fs::remove(p);
}

// /dev/full fails every write with ENOSPC, as a full disk does.
TEST(OutputFile, AFullDeviceIsAnErrorNamingThePathAndTheReason) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  try {
    write_output_file("/dev/full", std::string(100, 'x'));
    FAIL() << "a write to /dev/full succeeded";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write /dev/full: No space left on device");
    EXPECT_EQ(e.path(), fs::path("/dev/full"));
  }
}

TEST(OutputFile, AFolderThatDoesNotExistIsAnErrorNamingThePath) {
  try {
    write_output_file("/nonexistent-whirl-folder/x.svg", "x");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write /nonexistent-whirl-folder/x.svg: No such file or directory");
  }
}

}  // namespace
}  // namespace whirl
