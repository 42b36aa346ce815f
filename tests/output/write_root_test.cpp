// Fault injection: symbolic links planted inside a staging folder (in place of a folder, or of a file) are
// refused, never followed: nothing is written where they point, and the failure names the file (exit 1 as any
// failed write). Files are opened with openat(O_NOFOLLOW) below the staging folder's descriptor, which the
// guard (output/publish.hpp) holds from the moment it made the folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "output/publish.hpp"
#include "render/output_file.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;

class WriteRootTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("whirl-write-root-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "elsewhere");
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(WriteRootTest, ASymlinkedFolderInsideTheStagingFolderIsNotFollowed) {
  OutputFolder out("report", root_ / "r", {}, "--out r", false);
  ASSERT_FALSE(out.staging().empty());
  fs::create_directory_symlink(root_ / "elsewhere", out.staging() / "figures");
  try {
    write_output_file(out.staging() / "figures" / "a.svg", "<svg/>");
    FAIL() << "wrote through a planted symlink";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("figures/a.svg"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("symbolic link"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_output_folders(out.staging() / "figures" / "paper"), OutputError);
  EXPECT_TRUE(fs::is_empty(root_ / "elsewhere"));
}

TEST_F(WriteRootTest, ASymlinkedFileInsideTheStagingFolderIsNotFollowed) {
  OutputFolder out("report", root_ / "r", {}, "--out r", false);
  std::ofstream(root_ / "elsewhere" / "diff.md") << "the user's\n";
  make_output_folders(out.staging() / "data");
  fs::create_symlink(root_ / "elsewhere" / "diff.md", out.staging() / "data" / "x.csv");
  EXPECT_THROW(write_output_file(out.staging() / "data" / "x.csv", "a,b\n"), OutputError);
  std::ifstream in(root_ / "elsewhere" / "diff.md");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "the user's");
}

TEST_F(WriteRootTest, FoldersAndFilesBelowTheRootAreWrittenAndPublished) {
  {
    OutputFolder out("report", root_ / "r", {}, "--out r", false);
    make_output_folders(out.staging() / "figures" / "paper");
    write_output_file(out.staging() / "figures" / "paper" / "p.pdf", "%PDF");
    write_output_file(out.staging() / "index.html", "<html/>");
    out.publish("x");
  }
  EXPECT_TRUE(fs::is_regular_file(root_ / "r" / "figures" / "paper" / "p.pdf"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "r" / "index.html"));
  write_output_file(root_ / "after.txt", "outside any root: by path");  // the root ended with its folder
  EXPECT_TRUE(fs::is_regular_file(root_ / "after.txt"));
}

}  // namespace
}  // namespace whirl
