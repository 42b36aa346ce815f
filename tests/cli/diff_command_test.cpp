// End to end: the CI uses of whirl — `report --check` (exit 3), summary.md and junit.xml beside every
// report, and `whirl diff` (exit 4) — on reports/quick.toml, as a CI job runs them.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_whirl.hpp"

namespace fs = std::filesystem;
using whirl_test::Invocation;
using whirl_test::slurp;

namespace {

Invocation whirl(const std::string& arguments) {
  return whirl_test::run_captured(std::string(WHIRL_BINARY) + " " + arguments, "whirl-ci-cli");
}

const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";

// Each test renders only the reports it needs: CTest runs every test in a process of its own.
struct Reports {
  fs::path root;
  explicit Reports(const std::string& name)
      : root(fs::temp_directory_path() / ("whirl-ci-" + name + "-" + std::to_string(getpid()))) {
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~Reports() { fs::remove_all(root); }
  Invocation report(const std::string& args, const std::string& out) const {
    return whirl("report " + quick + " " + args + " --out " + (root / out).string());
  }
  nlohmann::json summary(const std::string& name) const {
    return nlohmann::json::parse(slurp(root / name / "summary.json"));
  }
  std::string path(const std::string& name) const { return (root / name).string(); }
};

TEST(ReportCheck, ExitsThreeOnAFailedClaimZeroWhenEveryClaimHoldsAndOnlyWithCheck) {
  const Reports r("check");
  // The quick study fails some of the paper's claims (the TVS onset, the period-2 and period-5 windows).
  const Invocation failed = r.report("--check", "failed");
  EXPECT_EQ(failed.status, 3) << failed.err;
  EXPECT_NE(failed.err.find("whirl report --check:"), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("TVS onset within 0.0100 of the paper's 0.70"), std::string::npos) << failed.err;
  EXPECT_TRUE(fs::is_regular_file(r.root / "failed" / "index.html"));  // the report is written either way
  EXPECT_EQ(r.summary("failed")["status"]["overall"], "fail");
  EXPECT_EQ(r.summary("failed")["schema_version"], 1);

  // The example: a claimed onset far from ours. Without --check the exit status ignores it.
  const Invocation far = r.report("--check --set paper.onset.pd=0.9", "far");
  EXPECT_EQ(far.status, 3);
  EXPECT_NE(far.err.find("PD onset within 0.0100 of the paper's 0.90: ours 0.4251, paper 0.9000, difference -0.4749"),
            std::string::npos)
      << far.err;
  EXPECT_EQ(r.report("--set paper.onset.pd=0.9", "unchecked").status, 0);

  const Invocation relaxed = r.report(
      "--check --set paper.intervals=[] --set paper.onset_tolerance=0.05 --set paper.delay_tolerance=0.1", "relaxed");
  EXPECT_EQ(relaxed.status, 0) << relaxed.err;
  const auto s = r.summary("relaxed");
  EXPECT_EQ(s["status"]["overall"], "pass");
  EXPECT_EQ(s["status"]["onset_tolerance"], 0.05);
  EXPECT_EQ(s["status"]["counts"]["pass"], 3);  // the PD and TVS onsets and the delay

  const Invocation bad = r.report("--check --set paper.onset_tolerance=-1", "bad");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("paper.onset_tolerance must be > 0 (got -1)"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(r.root / "bad"));
}

TEST(CiFiles, JunitHasOneWellFormedCasePerCheckAndTheDigestIsAShortTable) {
  const Reports r("files");
  ASSERT_EQ(
      r.report("--set sweep.count=16 --set stability.mathieu_grid=[8,4] --set figures.cascade_speeds=4", "q").status,
      0);
  const auto s = r.summary("q");
  const std::string xml = slurp(r.root / "q" / "junit.xml");
  int cases = 0;
  for (std::size_t at = xml.find("<testcase "); at != std::string::npos; at = xml.find("<testcase ", at + 1)) ++cases;
  // 2 paper onsets + the delay + one per [[paper.intervals]].
  EXPECT_EQ(cases, 3 + static_cast<int>(s["comparison"]["claims"].size()));
  EXPECT_EQ(static_cast<std::size_t>(cases), s["status"]["checks"].size());
  EXPECT_NE(xml.find("failures=\"" + std::to_string(s["status"]["counts"]["fail"].get<int>()) + "\""),
            std::string::npos);

  const std::string md = slurp(r.root / "q" / "summary.md");
  EXPECT_TRUE(md.starts_with("# whirl report: ")) << md;
  EXPECT_NE(md.find("**Status: "), std::string::npos);
  EXPECT_NE(md.find("| status | check | ours | paper | difference | detail |\n|---|---|---|---|---|---|\n"),
            std::string::npos);
  EXPECT_NE(md.find("PD onset within 0.0100 of the paper's 0.42 |"), std::string::npos) << md;
  EXPECT_LT(std::count(md.begin(), md.end(), '\n'), 60);

  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint not installed (libxml2-utils)";
  EXPECT_EQ(std::system(("xmllint --noout " + (r.root / "q" / "junit.xml").string()).c_str()), 0);
}

// What .ci/run relies on: the quick study is deterministic, and it agrees with the committed reference.
TEST(Diff, OfOneAndTwoThreadsIsEmptyAndTheCommittedReferenceHolds) {
  const Reports r("threads");
  ASSERT_EQ(r.report("--jobs 1 --no-cache", "one").status, 0);
  ASSERT_EQ(r.report("--jobs 2 --no-cache", "two").status, 0);
  const Invocation md = whirl("diff " + r.path("one") + " " + r.path("two"));
  EXPECT_EQ(md.status, 0) << md.out << md.err;
  EXPECT_NE(md.out.find("No differences"), std::string::npos) << md.out;
  const Invocation json = whirl("diff " + r.path("one") + " " + r.path("two") + "/summary.json --format json");
  EXPECT_EQ(json.status, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_TRUE(j["empty"].get<bool>());
  EXPECT_EQ(j["onsets"].size(), 0u);
  ASSERT_EQ(j["notes"].size(), 1u);  // NEW is a bare summary.json
  EXPECT_NE(j["notes"][0].get<std::string>().find("no sweep tables"), std::string::npos);

  const std::string reference = std::string(WHIRL_SOURCE_DIR) + "/tests/golden/quick-summary.json";
  const Invocation ci = whirl("diff " + reference + " " + r.path("two"));
  EXPECT_EQ(ci.status, 0) << "the quick study drifted from the committed reference; if that is intended, run "
                             "scripts/update-reference\n"
                          << ci.out << ci.err;
}

TEST(Diff, OfAChangedImbalanceNamesTheOnsetDriftAndExitsFour) {
  const Reports r("drift");
  ASSERT_EQ(r.report("", "base").status, 0);
  ASSERT_EQ(r.report("--set model.U=0.25", "u25").status, 0);
  const fs::path out = r.root / "diff-out";
  const Invocation run = whirl("diff " + r.path("base") + " " + r.path("u25") + " --out " + out.string());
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
  for (const char* f :
       {"diff.md", "pd-diff-bifurcation-x.svg", "pd-diff-bifurcation-x.png", "tvs-diff-bifurcation-x.png"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  // A looser tolerance lets the same drift pass.
  EXPECT_EQ(whirl("diff " + r.path("base") + " " + r.path("u25") + " --tolerance 0.5").status, 0);

  std::ofstream(r.root / "garbage.json") << "not json";
  const struct {
    std::string arguments, message;
  } bad[] = {
      {"diff " + r.path("nowhere") + " " + r.path("base"), "nowhere"},
      {"diff " + r.path("base") + " " + r.path("garbage.json"), "garbage.json: not valid JSON"},
      {"diff " + r.path("base") + " " + r.path("base") + " --tolerance 0", "--tolerance must be"},
      {"diff " + r.path("base") + " " + r.path("base") + " --format xml", "--format"},
  };
  for (const auto& c : bad) {
    const Invocation refused = whirl(c.arguments);
    EXPECT_EQ(refused.status, 2) << c.arguments << "\n" << refused.err;
    EXPECT_NE(refused.err.find(c.message), std::string::npos) << c.arguments << "\n" << refused.err;
  }
}

}  // namespace
