// Every status a user reads, against its cause: one small quick-study run whose claims are set so that they
// pass, fail or pass unexpectedly, and for each report the exit status of `whirl report --check`,
// summary.json, summary.md, junit.xml, the page (index.html) and the handout (handout.pdf) must say the same,
// with the same failing checks; then `whirl diff` of two of them (exit status, Markdown and JSON) must name
// exactly the checks whose status changed. The sweep is computed once; the other reports reuse the cache.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_whirl.hpp"

namespace fs = std::filesystem;
using whirl_test::Invocation;
using whirl_test::slurp;

namespace {

Invocation whirl(const std::string& arguments) {
  return whirl_test::run_captured(std::string(WHIRL_BINARY) + " " + arguments, "whirl-status-agreement");
}

const std::string quick = std::string(WHIRL_SOURCE_DIR) + "/reports/quick.toml";
// A coarse quick study (as CiFiles runs it): seconds, and the claims below are made from its own onsets.
const std::string small =
    " --set sweep.count=16 --set stability.mathieu_grid=[8,4] --set figures.cascade_speeds=4 "
    "--set paper.intervals=[] --set paper.expected_failures=[]";

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A check's name as the page writes it (the names hold an apostrophe: "the paper's").
std::string html_text(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '\'' ? std::string("&apos;") : std::string(1, c);
  return out;
}

std::string number(const nlohmann::json& v) { return v.dump(); }  // shortest round trip

struct Outputs {
  fs::path dir;
  Invocation run;
  nlohmann::json summary;
};

class StatusAgreement : public ::testing::Test {
 protected:
  fs::path root_ = fs::temp_directory_path() / ("whirl-status-" + std::to_string(getpid()));
  void SetUp() override {
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  Outputs report(const std::string& name, const std::string& args) const {
    Outputs o;
    o.dir = root_ / name;
    o.run = whirl("report " + quick + small + " " + args + " --out " + o.dir.string());
    if (fs::exists(o.dir / "summary.json")) o.summary = nlohmann::json::parse(slurp(o.dir / "summary.json"));
    return o;
  }
};

// The failing checks as summary.json lists them: status fail or unexpected-pass.
std::set<std::string> failing_names(const nlohmann::json& summary) {
  std::set<std::string> names;
  for (const nlohmann::json& c : summary["status"]["checks"])
    if (c["status"] == "fail" || c["status"] == "unexpected-pass") names.insert(c["name"].get<std::string>());
  return names;
}

// Each output of one report says `word` ("pass" or "fail") and names the same failing checks.
void expect_every_output_says(const Outputs& o, const std::string& word) {
  SCOPED_TRACE(o.dir.filename().string() + " should say " + word);
  ASSERT_TRUE(o.summary.is_object()) << o.run.err;
  const bool pass = word == "pass";
  EXPECT_EQ(o.run.status, pass ? 0 : 3) << o.run.err;
  EXPECT_EQ(o.summary["status"]["overall"], word);
  const std::set<std::string> failing = failing_names(o.summary);
  EXPECT_EQ(failing.empty(), pass);
  const nlohmann::json& counts = o.summary["status"]["counts"];
  EXPECT_EQ(counts.value("fail", 0) + counts.value("unexpected-pass", 0), static_cast<int>(failing.size()));
  // --check names each failing check on stderr.
  for (const std::string& name : failing) EXPECT_NE(o.run.err.find(name), std::string::npos) << o.run.err;

  const std::string md = slurp(o.dir / "summary.md");
  EXPECT_NE(md.find(pass ? "**Status: ✅ pass**" : "**Status: ❌ fail**"), std::string::npos) << md;
  EXPECT_EQ(count_of(md, "\n| ❌ "), static_cast<int>(failing.size())) << md;

  const std::string xml = slurp(o.dir / "junit.xml");
  EXPECT_EQ(count_of(xml, "failures=\"" + std::to_string(failing.size()) + "\""), 2) << xml;  // suites and suite
  EXPECT_EQ(count_of(xml, "<failure "), static_cast<int>(failing.size())) << xml;

  const std::string page = slurp(o.dir / "index.html");
  EXPECT_NE(page.find(std::string("<span class=\"badge badge-") + (pass ? "reproduced" : "not-found") +
                      "\">Status: " + word + "</span>"),
            std::string::npos);
  if (!pass) {
    // The page's one-line reason names the first failing check with its numbers.
    const std::size_t status = page.find("id=\"status\"");
    ASSERT_NE(status, std::string::npos);
    const std::string line = page.substr(status, page.find("</p>", status) - status);
    EXPECT_TRUE(std::any_of(failing.begin(), failing.end(), [&](const std::string& name) {
      return line.find(html_text(name)) != std::string::npos;
    })) << line;
  }

  if (std::system("command -v pdftotext >/dev/null 2>&1") != 0) return;
  const fs::path text = o.dir.string() + "-handout.txt";
  ASSERT_EQ(std::system(("pdftotext -l 1 '" + (o.dir / "handout.pdf").string() + "' '" + text.string() + "'").c_str()),
            0);
  const std::string sheet = slurp(text);
  const std::size_t status = sheet.find("Status");
  ASSERT_NE(status, std::string::npos) << sheet;
  const std::string block = sheet.substr(status, 400);
  const std::string other = pass ? "fail" : "pass";
  EXPECT_LT(block.find(word), block.find(other)) << block;  // the badge's word comes first
  EXPECT_NE(block.find(std::to_string(counts.value("pass", 0)) + " passed"), std::string::npos) << block;
}

TEST_F(StatusAgreement, EveryOutputStatesTheStatusItsChecksGiveAndTheDiffNamesWhatChanged) {
  // Our own onsets at this resolution: claims made from them pass, one moved off them fails.
  const Outputs plain = report("plain", "");
  ASSERT_EQ(plain.run.status, 0) << plain.run.err;
  const nlohmann::json& pd = plain.summary["controllers"]["pd"]["onset"]["up"];
  const nlohmann::json& tvs = plain.summary["controllers"]["tvs"]["onset"]["up"];
  ASSERT_TRUE(pd.is_number() && tvs.is_number()) << plain.summary["controllers"].dump();
  const double delay = tvs.get<double>() - pd.get<double>();
  const std::string ours = "--set paper.onset.pd=" + number(pd) + " --set paper.onset.tvs=" + number(tvs) +
                           " --set paper.delay=" + number(nlohmann::json(delay));

  const Outputs passing = report("pass", "--check " + ours);
  expect_every_output_says(passing, "pass");
  EXPECT_EQ(passing.summary["status"]["counts"]["pass"], 3);  // both onsets and the delay

  const Outputs failing = report("fail", "--check " + ours + " --set paper.onset.pd=" + number(pd.get<double>() + 0.1));
  expect_every_output_says(failing, "fail");
  // The PD onset only: the delay check compares our delay with paper.delay, which is still ours.
  EXPECT_EQ(failing_names(failing.summary), std::set<std::string>{failing.summary["status"]["checks"][0]["name"]});
  EXPECT_EQ(failing.summary["status"]["checks"][0]["id"], "onset.pd");

  // An expected failure that passes fails the report like a strict xfail, in every output.
  const Outputs fixed =
      report("fixed", "--check " + ours + " --set 'paper.expected_failures=[{id = \"onset.tvs\", reason = \"r\"}]'");
  expect_every_output_says(fixed, "fail");
  EXPECT_EQ(fixed.summary["status"]["counts"]["unexpected-pass"], 1);
  EXPECT_NE(slurp(fixed.dir / "junit.xml").find("<failure type=\"unexpected-pass\""), std::string::npos);

  // Without --check the same failing claims do not change the exit status (the report is written either way).
  EXPECT_EQ(report("unchecked", ours + " --set paper.onset.pd=" + number(pd.get<double>() + 0.1)).run.status, 0);

  // The diff: no change between a report and itself; the changed checks, and only those, between pass and fail.
  const Invocation same = whirl("diff " + passing.dir.string() + " " + passing.dir.string() + " --format json");
  EXPECT_EQ(same.status, 0) << same.err;
  EXPECT_FALSE(nlohmann::json::parse(same.out)["changed"].get<bool>());
  const fs::path diff_out = root_ / "diff";
  const Invocation changed =
      whirl("diff " + passing.dir.string() + " " + failing.dir.string() + " --out " + diff_out.string());
  EXPECT_EQ(changed.status, 4) << changed.err;
  const nlohmann::json d = nlohmann::json::parse(slurp(diff_out / "diff.json"));
  EXPECT_TRUE(d["changed"].get<bool>());
  EXPECT_NE(std::find(d["changed_kinds"].begin(), d["changed_kinds"].end(), "claims"), d["changed_kinds"].end());
  std::set<std::string> moved;
  for (const nlohmann::json& k : d["kinds"])
    if (k["kind"] == "claims")
      for (const nlohmann::json& row : k["differences"]) {
        EXPECT_EQ(row["old"], "pass");
        EXPECT_EQ(row["new"], "fail");
        moved.insert(row["check"].get<std::string>());
      }
  EXPECT_EQ(moved, failing_names(failing.summary));
  const std::string md = slurp(diff_out / "diff.md");
  EXPECT_NE(md.find("**❌ Changed: "), std::string::npos) << md;
  EXPECT_NE(md.find("claims"), std::string::npos) << md;
  EXPECT_EQ(md.find("✅ No change"), std::string::npos) << md;
  EXPECT_NE(changed.out.find("Changed"), std::string::npos) << changed.out;
}

}  // namespace
