// End to end: the CI uses of whirl — `report --check` (exit 3), summary.md and junit.xml beside every
// report, and `whirl diff` (exit 4) — on reports/quick.toml, as a CI job runs them.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct Invocation {
  int status;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Invocation whirl(const std::string& arguments) {
  const fs::path dir = fs::temp_directory_path() / ("whirl-ci-cli-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string command = std::string(WHIRL_BINARY) + " " + arguments + " >" + (dir / "out").string() + " 2>" +
                              (dir / "err").string();
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";

// Three computed reports (one and two threads, and U = 0.25) and two that reuse the cache with other claims.
class CiRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("whirl-ci-" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    const auto report = [](const std::string& args, const std::string& out) {
      return new Invocation(whirl("report " + quick + " " + args + " --out " + (root_ / out).string()));
    };
    one_ = report("--jobs 1 --no-cache --check", "one");
    two_ = report("--jobs 2", "two");
    far_onset_ = report("--check --set paper.onset.pd=0.9", "far");
    relaxed_ = report("--check --set paper.intervals=[] --set paper.onset_tolerance=0.05 --set paper.delay_tolerance=0.1",
                      "relaxed");
    drifted_ = report("--set model.U=0.25", "u25");
  }
  static void TearDownTestSuite() {
    for (Invocation* i : {one_, two_, far_onset_, relaxed_, drifted_}) delete i;
    fs::remove_all(root_);
  }
  static nlohmann::json summary(const std::string& name) { return nlohmann::json::parse(slurp(root_ / name / "summary.json")); }
  static fs::path root_;
  static Invocation *one_, *two_, *far_onset_, *relaxed_, *drifted_;
};
fs::path CiRun::root_;
Invocation *CiRun::one_, *CiRun::two_, *CiRun::far_onset_, *CiRun::relaxed_, *CiRun::drifted_;

TEST_F(CiRun, CheckExitsThreeOnAFailedClaimAndTheStatusIsUnchangedWithoutIt) {
  // The quick study fails some of the paper's claims (the TVS onset, the period-2 and period-5 windows).
  EXPECT_EQ(one_->status, 3) << one_->err;
  EXPECT_NE(one_->err.find("whirl report --check:"), std::string::npos) << one_->err;
  EXPECT_NE(one_->err.find("TVS onset within 0.0100 of the paper's 0.70"), std::string::npos) << one_->err;
  EXPECT_TRUE(fs::is_regular_file(root_ / "one" / "index.html"));  // the report is written either way
  EXPECT_EQ(two_->status, 0) << two_->err;
  EXPECT_EQ(summary("two")["status"]["overall"], "fail");
  EXPECT_EQ(summary("two")["schema_version"], 1);
}

TEST_F(CiRun, CheckNamesAFarOffOnsetWithItsNumbers) {
  EXPECT_EQ(far_onset_->status, 3);
  EXPECT_NE(far_onset_->err.find("PD onset within 0.0100 of the paper's 0.90: ours 0.4251, paper 0.9000, difference -0.4749"),
            std::string::npos)
      << far_onset_->err;
  const auto s = summary("far");
  for (const auto& c : s["status"]["checks"])
    if (c["id"] == "onset.pd") {
      EXPECT_EQ(c["status"], "fail");
      EXPECT_NEAR(c["difference"].get<double>(), -0.475, 0.001);
    }
}

TEST_F(CiRun, CheckExitsZeroWhenEveryClaimHoldsWithinTheStudysTolerances) {
  EXPECT_EQ(relaxed_->status, 0) << relaxed_->err;
  const auto s = summary("relaxed");
  EXPECT_EQ(s["status"]["overall"], "pass");
  EXPECT_EQ(s["status"]["onset_tolerance"], 0.05);
  EXPECT_EQ(s["status"]["counts"]["pass"], 3);  // the PD and TVS onsets and the delay
}

TEST_F(CiRun, CheckStillExitsTwoOnBadInput) {
  const Invocation run = whirl("report " + quick + " --check --set paper.onset_tolerance=-1 --out " + (root_ / "bad").string());
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("paper.onset_tolerance must be > 0 (got -1)"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(root_ / "bad"));
}

TEST_F(CiRun, JunitHasOneWellFormedTestCasePerClaimAndOnsetTolerance) {
  const auto s = summary("two");
  const std::string xml = slurp(root_ / "two" / "junit.xml");
  int cases = 0;
  for (std::size_t at = xml.find("<testcase "); at != std::string::npos; at = xml.find("<testcase ", at + 1)) ++cases;
  // 2 paper onsets + the delay + one per [[paper.intervals]].
  EXPECT_EQ(cases, 3 + static_cast<int>(s["comparison"]["claims"].size()));
  EXPECT_EQ(static_cast<std::size_t>(cases), s["status"]["checks"].size());
  EXPECT_NE(xml.find("failures=\"" + std::to_string(s["status"]["counts"]["fail"].get<int>()) + "\""), std::string::npos);
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint not installed (libxml2-utils)";
  EXPECT_EQ(std::system(("xmllint --noout " + (root_ / "two" / "junit.xml").string()).c_str()), 0);
}

TEST_F(CiRun, SummaryMarkdownIsAShortTableOpeningWithTheStatus) {
  const std::string md = slurp(root_ / "two" / "summary.md");
  EXPECT_TRUE(md.starts_with("# whirl report: ")) << md;
  EXPECT_NE(md.find("**Status: ❌ fail**"), std::string::npos);
  EXPECT_NE(md.find("| status | check | ours | paper | difference | detail |\n|---|---|---|---|---|---|\n"), std::string::npos);
  EXPECT_NE(md.find("| ✅ pass | PD onset within 0.0100 of the paper's 0.42 |"), std::string::npos) << md;
  EXPECT_LT(std::count(md.begin(), md.end(), '\n'), 60);
}

TEST_F(CiRun, DiffOfOneAndTwoThreadsIsEmptyAndExitsZero) {
  ASSERT_EQ(two_->status, 0);
  const Invocation md = whirl("diff " + (root_ / "one").string() + " " + (root_ / "two").string());
  EXPECT_EQ(md.status, 0) << md.out << md.err;
  EXPECT_NE(md.out.find("No differences"), std::string::npos) << md.out;
  const Invocation json = whirl("diff " + (root_ / "one").string() + " " + (root_ / "two" / "summary.json").string() +
                                " --format json");
  EXPECT_EQ(json.status, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_TRUE(j["empty"].get<bool>());
  EXPECT_EQ(j["onsets"].size(), 0u);
  ASSERT_EQ(j["notes"].size(), 1u);  // NEW is a bare summary.json
  EXPECT_NE(j["notes"][0].get<std::string>().find("no sweep tables"), std::string::npos);
}

TEST_F(CiRun, DiffNamesTheOnsetDriftOfAChangedImbalanceAndExitsFour) {
  ASSERT_EQ(drifted_->status, 0) << drifted_->err;
  const fs::path out = root_ / "diff-out";
  const Invocation run = whirl("diff " + (root_ / "two").string() + " " + (root_ / "u25").string() + " --out " + out.string());
  EXPECT_EQ(run.status, 4) << run.out << run.err;
  EXPECT_NE(run.out.find("Drift beyond the tolerance 0.0100"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("TVS onset (up) 0.7280 → "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("### Speeds whose class changed"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(out / "diff.json"));
  EXPECT_TRUE(j["beyond_tolerance"].get<bool>());
  bool tvs = false;
  for (const auto& o : j["onsets"])
    if (o["controller"] == "tvs") tvs = o["beyond_tolerance"].get<bool>() && std::abs(o["drift"].get<double>()) > 0.01;
  EXPECT_TRUE(tvs) << j.dump(2);
  for (const char* f : {"diff.md", "pd-diff-bifurcation-x.svg", "pd-diff-bifurcation-x.png", "tvs-diff-bifurcation-x.png"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  // A looser tolerance lets the same drift pass.
  EXPECT_EQ(whirl("diff " + (root_ / "two").string() + " " + (root_ / "u25").string() + " --tolerance 0.5").status, 0);
}

TEST_F(CiRun, DiffOfUnreadableSidesIsBadInput) {
  std::ofstream(root_ / "garbage.json") << "not json";
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"diff " + (root_ / "nowhere").string() + " " + (root_ / "two").string(), "nowhere"},
      {"diff " + (root_ / "two").string() + " " + (root_ / "garbage.json").string(), "garbage.json: not valid JSON"},
      {"diff " + (root_ / "two").string() + " " + (root_ / "two").string() + " --tolerance 0", "--tolerance must be"},
      {"diff " + (root_ / "two").string() + " " + (root_ / "two").string() + " --format xml", "--format"},
  };
  for (const auto& c : cases) {
    const Invocation run = whirl(c.arguments);
    EXPECT_EQ(run.status, 2) << c.arguments << "\n" << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.arguments << "\n" << run.err;
  }
}

}  // namespace
