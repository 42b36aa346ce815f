// End to end: the CI uses of whirl — `report --check` (exit 3), summary.md and junit.xml beside every
// report, and `whirl diff` (exit 4) — on reports/quick.toml, as a CI job runs them.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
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

TEST(ReportCheck, ExitsZeroWhenExactlyTheExpectedClaimsFailAndThreeOtherwise) {
  const Reports r("check");
  // The quick study fails five of the paper's claims and lists exactly those in [[paper.expected_failures]].
  const Invocation expected = r.report("--check", "expected");
  EXPECT_EQ(expected.status, 0) << expected.err;
  EXPECT_TRUE(fs::is_regular_file(r.root / "expected" / "index.html"));
  const auto e = r.summary("expected");
  EXPECT_EQ(e["status"]["overall"], "pass");
  EXPECT_EQ(e["status"]["counts"]["expected-fail"], 5);
  EXPECT_EQ(e["status"]["counts"]["fail"], 0);
  EXPECT_EQ(e["status"]["counts"]["pass"], 4);
  EXPECT_EQ(e["schema_version"], 1);
  // The page, the digest and JUnit show them as expected failures, with the study's reason.
  const std::string page = slurp(r.root / "expected" / "index.html");
  EXPECT_NE(page.find("failed as expected"), std::string::npos);
  EXPECT_NE(page.find("TVS stays synchronous to Ω ≈ 0.728"), std::string::npos);
  const std::string md = slurp(r.root / "expected" / "summary.md");
  EXPECT_NE(md.find("5 failed as expected"), std::string::npos) << md;
  EXPECT_NE(md.find("⚠️ expected failure"), std::string::npos) << md;
  const std::string xml = slurp(r.root / "expected" / "junit.xml");
  EXPECT_NE(xml.find("failures=\"0\" errors=\"0\" skipped=\"5\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<skipped message=\"expected failure: with the calibrated gains"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("time=\"0.000\""), std::string::npos) << xml;  // real times (the run had no cache)

  // An expected failure that now passes: strict, like xfail.
  const Invocation fixed = r.report("--check --set paper.onset.tvs=0.728", "fixed");
  EXPECT_EQ(fixed.status, 3) << fixed.err;
  EXPECT_NE(fixed.err.find("TVS onset within 0.0100 of the paper's 0.73: fixed: remove it from expected_failures"),
            std::string::npos)
      << fixed.err;
  EXPECT_EQ(r.summary("fixed")["status"]["counts"]["unexpected-pass"], 1);

  // A claim not listed fails: a claimed onset far from ours. Without --check the exit status ignores it.
  const Invocation far = r.report("--check --set paper.onset.pd=0.9", "far");
  EXPECT_EQ(far.status, 3);
  EXPECT_NE(far.err.find("PD onset within 0.0100 of the paper's 0.90: ours 0.4251, paper 0.9000, difference -0.4749"),
            std::string::npos)
      << far.err;
  EXPECT_EQ(r.report("--set paper.onset.pd=0.9", "unchecked").status, 0);

  const Invocation relaxed = r.report(
      "--check --set paper.intervals=[] --set paper.expected_failures=[] --set paper.onset_tolerance=0.05 --set "
      "paper.delay_tolerance=0.1",
      "relaxed");
  EXPECT_EQ(relaxed.status, 0) << relaxed.err;
  const auto s = r.summary("relaxed");
  EXPECT_EQ(s["status"]["overall"], "pass");
  EXPECT_EQ(s["status"]["onset_tolerance"], 0.05);
  EXPECT_EQ(s["status"]["counts"]["pass"], 3);  // the PD and TVS onsets and the delay

  const Invocation bad = r.report("--check --set paper.onset_tolerance=-1", "bad");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("paper.onset_tolerance must be > 0 (got -1)"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(r.root / "bad"));
  // An expected failure that names no claim: refused before any computation, naming the key.
  const Invocation unknown =
      r.report("--check --set 'paper.expected_failures=[{id = \"pd-period-2\", reason = \"x\"}]'", "unknown");
  EXPECT_EQ(unknown.status, 2) << unknown.err;
  EXPECT_NE(unknown.err.find("paper.expected_failures[0].id must be the id of a check of the study's claims"),
            std::string::npos)
      << unknown.err;
  EXPECT_NE(unknown.err.find("(got \"pd-period-2\")"), std::string::npos) << unknown.err;
  EXPECT_FALSE(fs::exists(r.root / "unknown"));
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
  const int failures = s["status"]["counts"]["fail"].get<int>() + s["status"]["counts"]["unexpected-pass"].get<int>();
  EXPECT_NE(xml.find("failures=\"" + std::to_string(failures) + "\""), std::string::npos);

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
TEST(Diff, OfOneAndTwoThreadsHasNoChangeAndTheCommittedReferenceHolds) {
  const Reports r("threads");
  ASSERT_EQ(r.report("--jobs 1 --no-cache", "one").status, 0);
  ASSERT_EQ(r.report("--jobs 2 --no-cache", "two").status, 0);
  const Invocation md = whirl("diff " + r.path("one") + " " + r.path("two"));
  EXPECT_EQ(md.status, 0) << md.out << md.err;
  EXPECT_NE(md.out.find("**✅ No change** in the 10 compared kinds"), std::string::npos) << md.out;
  EXPECT_NE(md.out.find("No change in the inputs"), std::string::npos) << md.out;
  for (const char* kind : {"onsets", "delay", "envelope", "classes", "section-points", "claims", "maps", "details",
                           "paper-figures", "findings"})
    EXPECT_NE(md.out.find(std::string("| ") + kind + " | "), std::string::npos) << kind << "\n" << md.out;
  // A bare summary.json has no sweep tables: what cannot be compared is never "no change" (exit 4, not 0).
  const Invocation json = whirl("diff " + r.path("one") + " " + r.path("two") + "/summary.json --format json");
  EXPECT_EQ(json.status, 4) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_FALSE(j["changed"].get<bool>());
  EXPECT_EQ(j["not_compared_kinds"], nlohmann::json({"classes", "section-points"})) << j.dump();
  for (const auto& k : j["kinds"])
    EXPECT_EQ(k["state"], k["kind"] == "classes" || k["kind"] == "section-points" ? "not compared" : "no change")
        << k.dump();

  const std::string reference = std::string(WHIRL_SOURCE_DIR) + "/tests/golden/quick";
  const Invocation ci = whirl("diff " + reference + " " + r.path("two"));
  EXPECT_EQ(ci.status, 0) << "the quick study changed from the committed reference; if that is intended, run "
                             "scripts/update-reference\n"
                          << ci.out << ci.err;
  // The reference holds only what the diff reads, and stays small.
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(reference))
    if (entry.is_regular_file()) bytes += entry.file_size();
  EXPECT_LT(bytes, 400'000u);
  EXPECT_FALSE(fs::exists(fs::path(reference) / "index.html"));
}

// A copy of a real report edited in one place: `whirl diff` names exactly that kind and exits 4.
TEST(Diff, EachVerdictKindChangedAloneExitsFourNamingOnlyThatKind) {
  const Reports r("kinds");
  ASSERT_EQ(r.report("", "base").status, 0);
  const nlohmann::json base = r.summary("base");
  const auto copy_with = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit_summary,
                             const std::function<std::string(std::string)>& edit_pd_sweep = nullptr) {
    fs::copy(r.root / "base", r.root / name, fs::copy_options::recursive);
    nlohmann::json s = base;
    if (edit_summary) edit_summary(s);
    std::ofstream(r.root / name / "summary.json") << s.dump(2);
    if (edit_pd_sweep) {
      const fs::path csv = r.root / name / "data" / "pd-sweep-up.csv";
      const std::string text = edit_pd_sweep(slurp(csv));
      std::ofstream(csv) << text;
    }
  };
  // The rows of the first speed of PD's sweep, edited by `edit(fields)`.
  const auto first_speed = [](const std::function<void(std::vector<std::string>&)>& edit) {
    return [edit](std::string text) {
      std::istringstream in(text);
      std::string line, out, omega;
      std::getline(in, line);
      out = line + "\n";
      while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream fields(line);
        for (std::string cell; std::getline(fields, cell, ',');) f.push_back(cell);
        if (omega.empty()) omega = f[0];
        if (f[0] == omega) {
          edit(f);
          line = f[0];
          for (std::size_t i = 1; i < f.size(); ++i) line += "," + f[i];
        }
        out += line + "\n";
      }
      return out;
    };
  };
  ASSERT_EQ(base["controllers"]["pd"]["details"][0]["class"], "struck-stator");
  ASSERT_EQ(base["controllers"]["tvs"]["details"][0]["class"], "period-1");
  struct Case {
    std::string kind;
    std::function<void(nlohmann::json&)> edit;
    std::function<std::string(std::string)> sweep;
  };
  const auto plus = [](nlohmann::json& v, double by) { v = v.get<double>() + by; };
  const std::vector<Case> cases{
      {"onsets", [&](nlohmann::json& s) { plus(s["controllers"]["pd"]["onset"]["up"], 0.05); }, nullptr},
      {"delay", [&](nlohmann::json& s) { plus(s["comparison"]["delay"], 0.05); }, nullptr},
      // The example: the TVS struck band's upper end 1.55 → 1.9.
      {"envelope", [](nlohmann::json& s) { s["envelope"]["tvs"]["directions"]["up"]["struck-stator"][0]["to"] = 1.9; },
       nullptr},
      // The attractor census's basin fractions are band fields like any other.
      {"envelope", [&](nlohmann::json& s) { plus(s["envelope"]["tvs"]["census"]["bands"][1]["unsafe_fraction"], 0.1); },
       nullptr},
      {"classes", nullptr, first_speed([](std::vector<std::string>& f) {
         f[2] = std::string("period-2");
         f[3] = std::string("2");
       })},
      {"section-points", nullptr,
       first_speed([](std::vector<std::string>& f) { f[4] = std::to_string(std::stod(f[4]) + 0.05); })},
      {"claims", [](nlohmann::json& s) { s["status"]["checks"][0]["status"] = "fail"; }, nullptr},
      {"maps", [&](nlohmann::json& s) { plus(s["maps"][0]["onset"]["up"][0]["onset"]["omega"], 0.05); }, nullptr},
      {"details", [&](nlohmann::json& s) { plus(s["controllers"]["tvs"]["details"][0]["max_radius"], 0.05); }, nullptr},
      {"paper-figures", [](nlohmann::json& s) { s["paper_figures"][1]["verdict"] = "reproduced"; }, nullptr},
      {"findings", [](nlohmann::json& s) { s["findings"][0]["status"] = "reproduced"; }, nullptr},
  };
  for (const auto& c : cases) {
    if (fs::exists(r.root / c.kind)) fs::remove_all(r.root / c.kind);  // a second case of the same kind
    copy_with(c.kind, c.edit, c.sweep);
    const Invocation run = whirl("diff " + r.path("base") + " " + r.path(c.kind) + " --format json");
    EXPECT_EQ(run.status, 4) << c.kind << "\n" << run.out << run.err;
    if (run.status != 4) continue;
    const auto j = nlohmann::json::parse(run.out);
    EXPECT_EQ(j["changed_kinds"], nlohmann::json::array({c.kind})) << j.dump(2);
    const Invocation md = whirl("diff " + r.path("base") + " " + r.path(c.kind));
    EXPECT_NE(md.out.find("**❌ Changed: " + c.kind + "**"), std::string::npos) << md.out;
  }
  // The overlay figure is written for the classes case, with the report's axis labels.
  const fs::path out = r.root / "diff-out";
  EXPECT_EQ(whirl("diff " + r.path("base") + " " + r.path("classes") + " --out " + out.string()).status, 4);
  const std::string svg = slurp(out / "pd-diff-bifurcation-x.svg");
  EXPECT_NE(svg.find("x/g₀"), std::string::npos);
  EXPECT_NE(svg.find("Ω = ω/ω"), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(out / "diff.md"));
  EXPECT_TRUE(fs::is_regular_file(out / "diff.json"));
  // A looser tolerance lets the onset drift pass; the tolerance is the command line's or OLD's, never NEW's.
  EXPECT_EQ(whirl("diff " + r.path("base") + " " + r.path("onsets") + " --tolerance 0.1").status, 0);
  nlohmann::json loose = base;
  loose["status"]["onset_tolerance"] = 0.1;
  loose["controllers"]["pd"]["onset"]["up"] = base["controllers"]["pd"]["onset"]["up"].get<double>() + 0.05;
  copy_with("loose", [&](nlohmann::json& s) { s = loose; });
  // NEW's own onset_tolerance (0.1) does not widen its gate; OLD's does.
  EXPECT_EQ(whirl("diff " + r.path("base") + " " + r.path("loose")).status, 4);
  EXPECT_EQ(whirl("diff " + r.path("loose") + " " + r.path("base")).status, 0);
}

TEST(Diff, OfAnOverrideOpensWithTheCauseAndRefusesBadInput) {
  const Reports r("drift");
  ASSERT_EQ(r.report("", "base").status, 0);
  ASSERT_EQ(r.report("--set controller.pd.p=1.30", "p130").status, 0);
  const Invocation run = whirl("diff " + r.path("base") + " " + r.path("p130"));
  EXPECT_EQ(run.status, 4) << run.out << run.err;
  EXPECT_NE(run.out.find("| overrides | none | --set controller.pd.p=1.30 |"), std::string::npos) << run.out;
  EXPECT_LT(run.out.find("### Inputs"), run.out.find("### Verdicts"));
  EXPECT_NE(run.out.find("**❌ Changed: onsets"), std::string::npos) << run.out;
  // Controllers are named by their labels in every table.
  EXPECT_EQ(run.out.find("| pd |"), std::string::npos) << run.out;

  std::ofstream(r.root / "garbage.json") << "not json";
  nlohmann::json other = r.summary("base");
  other["schema_version"] = 2;
  std::ofstream(r.root / "schema-2.json") << other.dump();
  const struct {
    std::string arguments, message;
  } bad[] = {
      {"diff " + r.path("nowhere") + " " + r.path("base"), "nowhere"},
      {"diff " + r.path("base") + " " + r.path("garbage.json"), "garbage.json: not valid JSON"},
      {"diff " + r.path("base") + " " + r.path("schema-2.json"), "schema-2.json: schema_version 2"},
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
