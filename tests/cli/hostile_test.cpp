// Hostile and careless input, driven through the built whirl binary on a tiny study (about a second a
// run): whirl never loses a user's files, never serves a wrong cached result, never hangs or runs
// unbounded on valid input, and refuses bad input with exit 2 before any computation.
#include <fcntl.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_whirl.hpp"

namespace fs = std::filesystem;
using whirl_test::Invocation;
using whirl_test::slurp;

namespace {

void spill(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// The binary under test: WHIRL_TEST_BINARY (e.g. an older build, to see these tests fail), else this build's.
std::string binary() {
  const char* given = std::getenv("WHIRL_TEST_BINARY");
  return given ? given : WHIRL_BINARY;
}

// Runs `whirl ARGUMENTS` in `cwd` with `environment` (e.g. "WHIRL_X=1 ") before it. A whirl killed by a
// signal has status 128 + signal (as `timeout` reports it).
Invocation whirl(const std::string& arguments, const fs::path& cwd = fs::temp_directory_path(),
                 const std::string& environment = "") {
  // A tiny run that has not finished in a minute hangs: `timeout` ends it with status 124.
  return whirl_test::run_captured(
      "cd '" + cwd.string() + "' && " + environment + "timeout 60 " + binary() + " " + arguments, "whirl-hostile-io");
}

// A study small enough to report in about a second: one controller, three sweep speeds, two figures.
const std::string tiny_study = R"([report]
name = "tiny"

[controller.pd]
kind = "pd"
p = 1.255
d = 0.045

[simulation]
transient_periods = 40
section_points = 8
samples_per_period = 32
tolerance = 1e-6

[sweep]
from = 0.3
to = 0.5
count = 3
section_points = 8
onset_tol = 0.05

[detail]
speeds = [0.4]
spectrum_periods = 16

[figures]
dpi = 50
formats = ["svg"]
include = ["bifurcation-x", "orbit"]

[stability]
mathieu_grid = [4, 4]
floquet = false
)";

// A fresh folder per test with the tiny study in root/s/tiny.toml.
class Hostile : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("whirl-hostile-" + std::to_string(getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "s");
    study_ = root_ / "s" / "tiny.toml";
    spill(study_, tiny_study);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  // `whirl report STUDY --out OUT EXTRA`
  Invocation report(const fs::path& out, const std::string& extra = "", const std::string& environment = "") {
    return whirl("report " + study_.string() + " --out " + out.string() + " " + extra, root_, environment);
  }
  // A study file beside the tiny one with `replace` substituted for `find` (or appended when find is empty).
  fs::path variant(const std::string& name, const std::string& find, const std::string& replace) {
    std::string text = tiny_study;
    if (find.empty())
      text += replace;
    else
      text.replace(text.find(find), find.size(), replace);
    const fs::path p = root_ / "s" / name;
    spill(p, text);
    return p;
  }
  static bool complete_report(const fs::path& dir) {
    return fs::is_regular_file(dir / ".whirl-report") && fs::is_regular_file(dir / "index.html") &&
           fs::is_regular_file(dir / "summary.json") && fs::is_regular_file(dir / "handout.pdf") &&
           slurp(dir / "index.html").find("</html>") != std::string::npos;
  }
  fs::path root_;
  fs::path study_;
};

// No computation was started: nothing was cached and no staging folder is left.
void expect_nothing_computed(const fs::path& parent) {
  EXPECT_FALSE(fs::exists(parent / ".whirl-cache")) << "computation started before the --out check";
}

// ---- 1. --out never deletes or replaces what whirl did not write ----

TEST_F(Hostile, OutOntoTheStudyFolderIsRefusedAndLosesNothing) {
  spill(root_ / "s" / "notes.txt", "my notes");
  fs::create_directories(root_ / "s" / "sub");
  spill(root_ / "s" / "sub" / "keep.txt", "keep");
  const Invocation run = report(root_ / "s");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("--out"), std::string::npos) << run.err;
  EXPECT_EQ(slurp(root_ / "s" / "notes.txt"), "my notes");
  EXPECT_EQ(slurp(root_ / "s" / "sub" / "keep.txt"), "keep");
  EXPECT_TRUE(fs::is_regular_file(study_));
  expect_nothing_computed(root_);
}

TEST_F(Hostile, OutOntoAUserFolderIsRefused) {
  fs::create_directories(root_ / "mine");
  spill(root_ / "mine" / "notes.txt", "my notes");
  const Invocation run = report(root_ / "mine");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("not a whirl report"), std::string::npos) << run.err;
  EXPECT_EQ(slurp(root_ / "mine" / "notes.txt"), "my notes");
  expect_nothing_computed(root_);
}

TEST_F(Hostile, OutOntoAFileIsRefused) {
  spill(root_ / "file.txt", "a file");
  const Invocation run = report(root_ / "file.txt");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_EQ(slurp(root_ / "file.txt"), "a file");
  expect_nothing_computed(root_);
}

TEST_F(Hostile, OutOntoRootDotDotDotParentOrCacheIsRefused) {
  fs::create_directories(root_ / "s" / ".whirl-cache");
  for (const std::string& out : {std::string("/"), std::string("."), std::string(".."), root_.string(),
                                 (root_ / "s" / ".whirl-cache").string(), (root_ / "s" / ".").string()}) {
    const Invocation run = whirl("report " + study_.string() + " --out " + out, root_ / "s");
    EXPECT_EQ(run.status, 2) << out << "\n" << run.err;
    EXPECT_NE(run.err.find("--out"), std::string::npos) << out << "\n" << run.err;
  }
  EXPECT_TRUE(fs::is_regular_file(study_));
  EXPECT_TRUE(fs::is_empty(root_ / "s" / ".whirl-cache"));
}

TEST_F(Hostile, AnEmptyFolderAndItsOwnReportMayBeReplacedAndTheMarkerIsWrittenLast) {
  fs::create_directories(root_ / "empty");
  const Invocation first = report(root_ / "empty");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_TRUE(complete_report(root_ / "empty"));
  const auto marker = nlohmann::json::parse(slurp(root_ / "empty" / ".whirl-report"));
  EXPECT_TRUE(marker.contains("schema_version"));
  const Invocation second = report(root_ / "empty");
  EXPECT_EQ(second.status, 0) << second.err;
  EXPECT_TRUE(complete_report(root_ / "empty"));
}

TEST_F(Hostile, ReportNamesThatAreNotPlainFolderNamesAreValidationErrors) {
  const std::string long_name(101, 'a');
  for (const std::string& name : {std::string(".whirl-cache"), std::string("."), std::string(".."), long_name}) {
    const fs::path p = variant("named.toml", "name = \"tiny\"", "name = \"" + name + "\"");
    const Invocation run = whirl("report " + p.string(), root_);
    EXPECT_EQ(run.status, 2) << name << "\n" << run.err;
    EXPECT_NE(run.err.find("report.name"), std::string::npos) << name << "\n" << run.err;
    EXPECT_NE(run.err.find("named.toml:2:"), std::string::npos) << name << "\n" << run.err;
    EXPECT_EQ(run.err.find("--out"), std::string::npos) << "blames --out: " << run.err;
  }
  // Without [report] name, the stem of "..toml" is "." and must be refused too.
  std::string text = tiny_study;
  text.erase(0, text.find("[controller.pd]"));
  spill(root_ / "s" / "..toml", text);
  const Invocation run = whirl("report " + (root_ / "s" / "..toml").string(), root_);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("report.name"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::is_regular_file(root_ / "s" / "..toml"));
}

// ---- 2. the cache never lies ----

std::vector<fs::path> cache_entries(const fs::path& cache) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(cache))
    if (e.path().extension() == ".cbor") entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  return entries;
}

std::string stable_summary(const fs::path& report) {
  auto j = nlohmann::json::parse(slurp(report / "summary.json"));
  j.erase("provenance");
  return j.dump();
}

int lines_containing(const std::string& text, const std::string& what) {
  int n = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) n += line.find(what) != std::string::npos;
  return n;
}

TEST_F(Hostile, CorruptedSwappedTruncatedOrMisshapenCacheEntriesAreRecomputed) {
  ASSERT_EQ(report(root_ / "r").status, 0);
  const std::string truth = stable_summary(root_ / "r");
  const fs::path cache = root_ / ".whirl-cache";
  std::vector<fs::path> entries = cache_entries(cache);
  ASSERT_GE(entries.size(), 2u);

  // A one-byte flip in the middle of every entry (inside the payload's numbers).
  for (const fs::path& e : entries) {
    std::string bytes = slurp(e);
    bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x01);
    spill(e, bytes);
  }
  Invocation run = report(root_ / "r");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(stable_summary(root_ / "r"), truth);
  EXPECT_EQ(lines_containing(run.err, "discarded"), 1) << run.err;
  EXPECT_NE(run.err.find("recomputed"), std::string::npos) << run.err;

  // The recomputed entries are good again: the next run reuses them silently.
  run = report(root_ / "r");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(lines_containing(run.err, "discarded"), 0) << run.err;
  EXPECT_EQ(stable_summary(root_ / "r"), truth);

  // Two entries swapped.
  entries = cache_entries(cache);
  fs::rename(entries[0], cache / "swap");
  fs::rename(entries[1], entries[0]);
  fs::rename(cache / "swap", entries[1]);
  run = report(root_ / "r");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(stable_summary(root_ / "r"), truth);
  EXPECT_EQ(lines_containing(run.err, "discarded"), 1) << run.err;

  // Truncated, and valid CBOR of the wrong shape.
  entries = cache_entries(cache);
  spill(entries[0], slurp(entries[0]).substr(0, 40));
  const std::vector<std::uint8_t> wrong = nlohmann::json::to_cbor(nlohmann::json{{"payload", 5}});
  spill(entries[1], std::string(wrong.begin(), wrong.end()));
  run = report(root_ / "r");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(stable_summary(root_ / "r"), truth);
  EXPECT_EQ(lines_containing(run.err, "discarded"), 1) << run.err;
}

TEST_F(Hostile, StrayCacheTemporariesOfDeadProcessesAreRemoved) {
  ASSERT_EQ(report(root_ / "r").status, 0);
  const fs::path cache = root_ / ".whirl-cache";
  // A PID above pid_max is never alive.
  const fs::path dead = cache / "0123456789abcdef.cbor.tmp-99999999-1";
  const fs::path live = cache / ("0123456789abcdef.cbor.tmp-" + std::to_string(getpid()) + "-1");
  spill(dead, "half an entry");
  spill(live, "being written");
  ASSERT_EQ(report(root_ / "r").status, 0);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
}

// ---- 4. a kill at any moment leaves the old or the new report complete ----

// WHIRL_TEST_KILL_AT=<step> makes whirl SIGKILL itself at that step of publishing.
TEST_F(Hostile, AKillAtAnyPublishingStepLeavesACompleteReportAndTheNextRunCleansUp) {
  ASSERT_EQ(report(root_ / "r").status, 0);
  for (const std::string& environment : {std::string(), std::string("WHIRL_TEST_NO_RENAME_EXCHANGE=1 ")}) {
    const bool fallback = !environment.empty();  // two renames instead of one atomic exchange
    for (const char* step : {"staged", fallback ? "between-renames" : "set-aside", "exchanged", "published"}) {
      const Invocation killed =
          report(root_ / "r", "--set title=\\\"new\\\"", environment + "WHIRL_TEST_KILL_AT=" + step + " ");
      EXPECT_EQ(killed.status, 128 + SIGKILL) << environment << step << " did not stop the run: " << killed.err;
      // Only between the two renames of the fallback is the target missing; the next run restores it.
      if (fallback && std::string(step) == "between-renames") {
        EXPECT_FALSE(fs::exists(root_ / "r"));
      } else {
        EXPECT_TRUE(complete_report(root_ / "r")) << environment << step;
      }
      const Invocation next = report(root_ / "r");
      ASSERT_EQ(next.status, 0) << environment << step << "\n" << next.err;
      EXPECT_TRUE(complete_report(root_ / "r")) << environment << step;
      for (const auto& e : fs::directory_iterator(root_)) {
        const std::string name = e.path().filename().string();
        EXPECT_TRUE(name == "r" || name == ".whirl-cache" || name == "s") << environment << step << ": left " << name;
      }
    }
  }
}

// Only what carries whirl's own staging marker, naming this folder and a process that is gone, is cleaned up;
// a look-alike sibling a user (or another program) made is left alone, whatever its number.
TEST_F(Hostile, StaleStagingFoldersOfDeadProcessesAreRemovedAndForeignOrLiveOnesKept) {
  ASSERT_EQ(report(root_ / "r").status, 0);
  // start: the process's start time as whirl records it (-1: unknown, then a live PID counts as the same run).
  const auto mark = [&](const fs::path& dir, long pid, long long start = 1) {
    fs::create_directories(dir);
    spill(dir / ".whirl-staging",
          nlohmann::json{{"target", "r"}, {"pid", pid}, {"start", start}, {"run", "earlier"}}.dump());
  };
  mark(root_ / ".r.tmp-99999999", 99999999);
  mark(root_ / ".r.old-99999998", 99999998);
  for (const char* foreign : {".r.old-1", ".r.old-99999997", ".r.tmp-99999996"}) {
    fs::create_directories(root_ / foreign);
    spill(root_ / foreign / "keep.txt", "mine");
  }
  mark(root_ / ".r.tmp-99999995", 12345);  // a marker naming another process: not this folder's
  const fs::path live = root_ / (".r.tmp-" + std::to_string(getpid()));
  mark(live, getpid(), -1);
  const fs::path reused = root_ / ".r.tmp-1";  // PID 1 runs, but started at another time: a reused number
  mark(reused, 1, 1234567890123LL);
  ASSERT_EQ(report(root_ / "r").status, 0);
  EXPECT_FALSE(fs::exists(root_ / ".r.tmp-99999999"));
  EXPECT_FALSE(fs::exists(root_ / ".r.old-99999998"));
  for (const char* foreign : {".r.old-1", ".r.old-99999997", ".r.tmp-99999996"})
    EXPECT_EQ(slurp(root_ / foreign / "keep.txt"), "mine") << foreign;
  EXPECT_TRUE(fs::exists(root_ / ".r.tmp-99999995"));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_FALSE(fs::exists(reused));
  // With the target missing, a foreign look-alike holding a marker-like file is not "restored" into place.
  fs::remove_all(root_ / "r");
  fs::create_directories(root_ / ".r.old-99999994");
  spill(root_ / ".r.old-99999994" / ".whirl-report", "{}");
  spill(root_ / ".r.old-99999994" / "keep.txt", "mine");
  ASSERT_EQ(report(root_ / "r").status, 0);
  EXPECT_EQ(slurp(root_ / ".r.old-99999994" / "keep.txt"), "mine");
  EXPECT_TRUE(complete_report(root_ / "r"));
}

// A folder that appears at DIR after the guard approved "nothing there" (while the report computes) is
// never replaced: exit 2, the user's folder untouched, the new report kept in its staging folder, named.
TEST_F(Hostile, AFolderCreatedAtDirWhileComputingIsKeptAndTheNewReportIsKeptAside) {
  const fs::path err = root_ / "race.err";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    const std::string bin = binary(), study = study_.string(), out = (root_ / "r").string();
    ::execl(bin.c_str(), bin.c_str(), "report", study.c_str(), "--out", out.c_str(), "--no-cache",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait for the run to start computing (its staging folder exists), stop it, make the user's folder.
  const fs::path staging = root_ / (".r.tmp-" + std::to_string(child));
  bool started = false;
  for (int i = 0; i < 20000 && !started; ++i) {
    started = fs::exists(staging);
    if (!started) ::usleep(200);
  }
  ::kill(child, SIGSTOP);
  fs::create_directories(root_ / "r");
  spill(root_ / "r" / "notes.txt", "my notes");
  ::kill(child, SIGCONT);
  int raw = 0;
  ::waitpid(child, &raw, 0);
  ASSERT_TRUE(started) << "the run never made its staging folder";
  ASSERT_TRUE(WIFEXITED(raw));
  const std::string message = slurp(err);
  EXPECT_EQ(WEXITSTATUS(raw), 2) << message;
  EXPECT_EQ(slurp(root_ / "r" / "notes.txt"), "my notes");
  EXPECT_EQ(std::distance(fs::directory_iterator(root_ / "r"), fs::directory_iterator()), 1);
  EXPECT_NE(message.find("appeared while whirl computed"), std::string::npos) << message;
  EXPECT_NE(message.find(staging.string()), std::string::npos) << message;
  EXPECT_TRUE(complete_report(staging)) << "the new report is not kept where the message says";
  // Kept for the user: the next run's cleanup leaves it alone (it is no longer marked as staging).
  fs::remove_all(root_ / "r");
  ASSERT_EQ(report(root_ / "other").status, 0);
  ASSERT_EQ(report(root_ / "r").status, 0);
  EXPECT_TRUE(complete_report(staging));
}

// Files a user added to a report folder are foreign: refused with exit 2 naming them, unless --force.
TEST_F(Hostile, FilesAUserAddedToAReportFolderAreRefusedNamedUnlessForce) {
  ASSERT_EQ(report(root_ / "r").status, 0);
  spill(root_ / "r" / "notes.txt", "my notes");
  spill(root_ / "elsewhere.txt", "outside");
  fs::create_symlink(root_ / "elsewhere.txt", root_ / "r" / "data" / "link.csv");
  const Invocation refused = report(root_ / "r");
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("notes.txt"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("data/link.csv"), std::string::npos) << refused.err;
  EXPECT_EQ(slurp(root_ / "r" / "notes.txt"), "my notes");
  const Invocation forced = report(root_ / "r", "--force");
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_FALSE(fs::exists(root_ / "r" / "notes.txt"));
  EXPECT_EQ(slurp(root_ / "elsewhere.txt"), "outside");  // the link was removed, not followed
  EXPECT_TRUE(complete_report(root_ / "r"));
  // Every file whirl wrote is listed in the marker, so the next run replaces it without a word.
  EXPECT_EQ(report(root_ / "r").status, 0);
}

// A whirl folder is replaced only by the command that wrote it: a map never replaces a report.
TEST_F(Hostile, AMapNeverReplacesAReportFolderUnlessForce) {
  ASSERT_EQ(report(root_ / "r").status, 0);
  const std::string map = "map " + study_.string() + " --controller pd --param model.U=0.1:0.2:2 --omega 0.3:0.4:2";
  const Invocation refused = whirl(map + " --out " + (root_ / "r").string(), root_);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("holds the output of whirl report, not of whirl map"), std::string::npos) << refused.err;
  EXPECT_TRUE(complete_report(root_ / "r"));
  const Invocation forced = whirl(map + " --out " + (root_ / "r").string() + " --force", root_);
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_FALSE(fs::exists(root_ / "r" / "index.html"));
  EXPECT_TRUE(fs::is_regular_file(root_ / "r" / "pd-map-U.csv"));
}

// An --out that is a symbolic link (latest -> runs/r1) stays a link: the folder it names is replaced.
TEST_F(Hostile, AnOutThatIsASymlinkIsPublishedThroughAndStaysALink) {
  fs::create_directories(root_ / "runs");
  ASSERT_EQ(report(root_ / "runs" / "r1").status, 0);
  fs::create_directory_symlink(root_ / "runs" / "r1", root_ / "latest");
  const Invocation run = report(root_ / "latest", "--set title=\\\"through\\\"");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(fs::is_symlink(root_ / "latest"));
  EXPECT_NE(slurp(root_ / "runs" / "r1" / "index.html").find("through"), std::string::npos);
}

// A mount point cannot be renamed: refused up front, not after computing.
TEST_F(Hostile, AnOutOnAMountPointIsRefusedUpFront) {
  const Invocation run = report("/proc");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("mount point"), std::string::npos) << run.err;
  expect_nothing_computed(root_);
}

// whirl diff --out is guarded like every writer: a symlinked diff.md is never written through.
TEST_F(Hostile, DiffOutIsGuardedAndNeverWritesThroughASymlink) {
  ASSERT_EQ(report(root_ / "a").status, 0);
  ASSERT_EQ(report(root_ / "b").status, 0);
  spill(root_ / "precious.txt", "precious");
  fs::create_directories(root_ / "d");
  fs::create_symlink(root_ / "precious.txt", root_ / "d" / "diff.md");
  const std::string diff = "diff " + (root_ / "a").string() + " " + (root_ / "b").string() + " --out ";
  const Invocation users = whirl(diff + (root_ / "d").string(), root_);
  EXPECT_EQ(users.status, 2) << users.err;
  EXPECT_EQ(slurp(root_ / "precious.txt"), "precious");
  // A folder whirl diff wrote, with diff.md then replaced by a link: foreign, refused; with --force the
  // folder is replaced and the file the link names is untouched.
  ASSERT_EQ(whirl(diff + (root_ / "e").string(), root_).status, 0);
  EXPECT_TRUE(fs::is_regular_file(root_ / "e" / ".whirl-report"));
  fs::remove(root_ / "e" / "diff.md");
  fs::create_symlink(root_ / "precious.txt", root_ / "e" / "diff.md");
  EXPECT_EQ(whirl(diff + (root_ / "e").string(), root_).status, 2);
  EXPECT_EQ(whirl(diff + (root_ / "e").string() + " --force", root_).status, 0);
  EXPECT_EQ(slurp(root_ / "precious.txt"), "precious");
  EXPECT_FALSE(fs::is_symlink(root_ / "e" / "diff.md"));
  // Neither side may be inside --out.
  EXPECT_EQ(whirl(diff + (root_ / "a").string(), root_).status, 2);
  EXPECT_TRUE(complete_report(root_ / "a"));
}

// Controller names read back from a summary.json are validated exactly as a study's: a name with a path
// never becomes a file name.
TEST_F(Hostile, DiffRefusesControllerNamesThatAreNotPlainNames) {
  ASSERT_EQ(report(root_ / "a").status, 0);
  fs::copy(root_ / "a", root_ / "b", fs::copy_options::recursive);
  const fs::path escape = root_ / "escaped";
  for (const std::string& name : {escape.string(), std::string("../up"), std::string("PD")}) {
    auto summary = nlohmann::json::parse(slurp(root_ / "a" / "summary.json"));
    summary["controllers"][name] = summary["controllers"]["pd"];
    summary["controllers"].erase("pd");
    spill(root_ / "b" / "summary.json", summary.dump());
    if (name == escape.string()) {
      fs::create_directories(escape.parent_path());
      fs::copy_file(root_ / "a" / "data" / "pd-sweep-up.csv", escape.string() + "-sweep-up.csv",
                    fs::copy_options::overwrite_existing);
    }
    const Invocation run = whirl(
        "diff " + (root_ / "a").string() + " " + (root_ / "b").string() + " --out " + (root_ / "d").string(), root_);
    EXPECT_EQ(run.status, 2) << name << "\n" << run.err;
    EXPECT_NE(run.err.find("controller name"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(escape.string() + "-diff-bifurcation-x.svg")) << name;
    EXPECT_FALSE(fs::exists(root_ / "d")) << name;
  }
}

// Absurd numbers are refused with the key and its range before any computation; a bisection never loops.
TEST_F(Hostile, AbsurdStatesPhasesTolerancesAndJobsAreExitTwoUpFront) {
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"--set sweep.onset_tol=1e-300", "sweep.onset_tol must be in [1e-09, 1]"},
      {"--set simulation.initial_state=[0.1,0,1e30,0]", "simulation.initial_state[2] must be in [-100, 100]"},
      {"--set simulation.initial_state=[0.1,0,0,1e150]", "simulation.initial_state[3] must be in [-100, 100]"},
      {"--set simulation.section_phase=1e15", "simulation.section_phase must be in"},
      {"--jobs 100000", "--jobs"},
  };
  for (const auto& c : cases) {
    const Invocation run = report(root_ / "r", c.arguments);
    EXPECT_EQ(run.status, 2) << c.arguments << "\n" << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.arguments << "\n" << run.err;
  }
  for (const char* command : {"sweep", "map", "attractors"}) {
    const std::string extra = std::string(command) == "map"          ? " --param model.U=0.1:0.2:2"
                              : std::string(command) == "attractors" ? " --omega 0.4"
                                                                     : "";
    const Invocation run =
        whirl(std::string(command) + " " + study_.string() + " --controller pd --jobs 100000" + extra, root_);
    EXPECT_EQ(run.status, 2) << command << "\n" << run.err;
  }
  expect_nothing_computed(root_);
  for (const auto& e : fs::directory_iterator(root_)) EXPECT_TRUE(e.path().filename() == "s") << "left " << e.path();
}

// ---- 3. a failed write is exit 1 naming the path and the OS reason; the previous report stays ----

TEST_F(Hostile, DiskFullIsExitOneNamingThePathAndTheReportStays) {
  // A tmpfs with room for one report but not for a second copy beside it (the staging folder).
  const fs::path disk = root_ / "disk";
  fs::create_directories(disk);
  if (mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=400k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root): " << std::strerror(errno);
  struct Unmount {
    fs::path p;
    ~Unmount() { umount2(p.c_str(), MNT_DETACH); }
  } unmount{disk};
  const Invocation first = report(disk / "r", "--no-cache");
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string before = slurp(disk / "r" / "index.html");
  const Invocation second = report(disk / "r", "--no-cache --set title=\\\"second\\\"");
  EXPECT_EQ(second.status, 1) << second.err;
  EXPECT_NE(second.err.find("No space left on device"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find(disk.string()), std::string::npos) << second.err;
  EXPECT_EQ(slurp(disk / "r" / "index.html"), before);
  EXPECT_TRUE(complete_report(disk / "r"));
  for (const auto& e : fs::directory_iterator(disk)) EXPECT_EQ(e.path().filename(), "r") << "left " << e.path();
}

// ---- 5. valid-looking input that would never end or eat the machine ----

TEST_F(Hostile, PhysicalFloorsAndCeilingsAreValidationErrors) {
  const struct {
    std::string set, message;
  } cases[] = {
      {"simulation.tolerance=1e-300", "simulation.tolerance must be in [1e-13, 0.001]"},
      {"sweep.count=1000000000", "sweep.count must be in [2, "},
      {"sweep.count=10000000000", "sweep.count must be in [2, "},
      {"simulation.transient_periods=2147483647", "simulation.transient_periods must be in [1, "},
      {"sweep.from=1e-9", "sweep.from must be in [0.001, 1000]"},
      {"detail.speeds=[1e-9]", "detail.speeds[0] must be in [0.001, 1000]"},
  };
  for (const auto& c : cases) {
    const Invocation run = report(root_ / "r", "--set " + c.set);
    EXPECT_EQ(run.status, 2) << c.set << "\n" << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.set << "\n" << run.err;
  }
  const Invocation orbit = whirl("orbit " + study_.string() + " --controller pd --omega 1e-9", root_);
  EXPECT_EQ(orbit.status, 2) << orbit.err;
  EXPECT_NE(orbit.err.find("--omega must be in [0.001, 1000]"), std::string::npos) << orbit.err;
  expect_nothing_computed(root_);
}

TEST_F(Hostile, ARunThatCannotFinishIsRefusedWithItsEstimate) {
  const Invocation run = report(root_ / "r", "--set sweep.count=100000 --set simulation.transient_periods=1000000");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("estimate"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("forcing periods"), std::string::npos) << run.err;
  expect_nothing_computed(root_);
  const Invocation sweep =
      whirl("sweep " + study_.string() +
                " --controller pd --omega 0.001:0.002:100000 --set simulation.transient_periods=1000000",
            root_);
  EXPECT_EQ(sweep.status, 2) << sweep.err;
  EXPECT_NE(sweep.err.find("estimate"), std::string::npos) << sweep.err;
  // RK4's fixed steps count: 2000 speeds of 1008 periods at a million steps each is weeks, not minutes.
  const Invocation rk4 = report(root_ / "r",
                                "--set sweep.count=2000 --set simulation.transient_periods=1000 "
                                "--set simulation.method=rk4 --set simulation.steps_per_period=1000000");
  EXPECT_EQ(rk4.status, 2) << rk4.err;
  EXPECT_NE(rk4.err.find("estimate"), std::string::npos) << rk4.err;
  // Under an address-space limit (ulimit -v) the memory check reads the limit, not the machine's RAM:
  // 1000 speeds × 32000 section points × 32 bytes = 1.02 GB of results, over half of a 1.5 GB limit.
  const Invocation limited =
      report(root_ / "r", "--set sweep.count=1000 --set sweep.section_points=32000", "ulimit -v 1500000 && ");
  EXPECT_EQ(limited.status, 2) << limited.err;
  EXPECT_NE(limited.err.find("RLIMIT_AS"), std::string::npos) << limited.err;
  expect_nothing_computed(root_);
}

// ---- 6. crashes and late failures on input ----

TEST_F(Hostile, DeeplyNestedOrOverlongTomlIsRefusedBeforeParsing) {
  std::string header = "[a";
  for (int i = 0; i < 50000; ++i) header += ".a";
  spill(root_ / "s" / "deep.toml", header + "]\n");
  Invocation run = whirl("report " + (root_ / "s" / "deep.toml").string(), root_);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("deep.toml:1"), std::string::npos) << run.err;

  std::string nested = "x = ";
  for (int i = 0; i < 50000; ++i) nested += "[\n";
  spill(root_ / "s" / "nested.toml", nested);
  run = whirl("report " + (root_ / "s" / "nested.toml").string(), root_);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("nested.toml:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("nest"), std::string::npos) << run.err;
}

TEST_F(Hostile, ImpossiblePixelSizesAndOverlongNamesAreRefusedUpFront) {
  Invocation run =
      report(root_ / "r", "--set figures.dpi=1200 --set figures.size=[2000,2000] --set 'figures.formats=[\"png\"]'");
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("pixels"), std::string::npos) << run.err;
  expect_nothing_computed(root_);

  const std::string name(300, 'c');
  const fs::path p = variant("longname.toml", "[controller.pd]", "[controller." + name + "]");
  run = whirl("report " + p.string() + " --out " + (root_ / "r").string(), root_);
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_NE(run.err.find("longname.toml:"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("characters"), std::string::npos) << run.err;
  expect_nothing_computed(root_);
}

TEST_F(Hostile, BrokenTemplatesAreExitTwoWithFileAndLineBeforeComputing) {
  const fs::path templates = root_ / "templates";
  fs::copy(fs::path(WHIRL_SOURCE_DIR) / "templates", templates, fs::copy_options::recursive);
  const fs::path main = templates / "report.html.mustache";
  const std::string good = slurp(main);
  const struct {
    std::string broken, message;
  } cases[] = {
      {"\n\n<p>{{title</p>\n", "report.html.mustache:"},           // an unclosed tag
      {"\n\n{{#nothing}}\n", "report.html.mustache:"},             // an unclosed section
      {"\n\n{{> missing}}\n", "a partial named partials/<stem>"},  // a partial that is not there
  };
  for (const auto& c : cases) {
    spill(main, c.broken + good);
    const Invocation run = report(root_ / "r", "--templates " + templates.string());
    EXPECT_EQ(run.status, 2) << c.broken << "\n" << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.broken << "\n" << run.err;
    EXPECT_NE(run.err.find(":3:"), std::string::npos) << c.broken << "\n" << run.err;
    EXPECT_FALSE(fs::exists(root_ / "r"));
    expect_nothing_computed(root_);
  }
}

// ---- 8. smaller ----

// A speed the integrator cannot finish within its step budget is a classified result, quickly, with the
// reason; orbit and sweep exit 0 and print the class.
TEST_F(Hostile, AnExhaustedStepBudgetIsAnUnresolvedResultNotAHang) {
  const Invocation orbit =
      whirl("orbit " + study_.string() + " --controller pd --omega 0.45 --set simulation.step_budget=50", root_);
  ASSERT_EQ(orbit.status, 0) << orbit.err;
  const auto j = nlohmann::json::parse(orbit.out);
  EXPECT_EQ(j["class"], "unresolved") << orbit.out;
  EXPECT_NE(j["evidence"].get<std::string>().find("step budget of 50 steps exhausted at τ = "), std::string::npos)
      << j["evidence"];
  EXPECT_LE(j["stats"]["steps"].get<long>() + j["stats"]["rejected"].get<long>(), 50);
  const Invocation sweep =
      whirl("sweep " + study_.string() + " --controller pd --format csv --set simulation.step_budget=50", root_);
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  EXPECT_NE(sweep.out.find(",up,unresolved,,"), std::string::npos) << sweep.out;
  const Invocation refused =
      whirl("orbit " + study_.string() + " --controller pd --omega 0.45 --set simulation.step_budget=0", root_);
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("simulation.step_budget"), std::string::npos) << refused.err;
}

TEST_F(Hostile, AStruckStatorResultReportsTheLargestRadiusBeforeTheStrike) {
  // A large imbalance throws this rotor onto the pole face.
  const Invocation run = whirl("orbit " + study_.string() + " --controller pd --omega 1.0 --set model.U=0.9", root_);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto j = nlohmann::json::parse(run.out);
  ASSERT_EQ(j["class"], "struck-stator") << run.out;
  // A strike is |x| or |y| ≥ 0.98 (the pole face): the radius then is at least 0.98, and at most √2 of it.
  EXPECT_GE(j["max_radius"].get<double>(), 0.98);
  EXPECT_LT(j["max_radius"].get<double>(), 1.5);
}

}  // namespace
