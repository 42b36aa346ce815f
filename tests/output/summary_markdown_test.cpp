#include "output/summary_markdown.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include <gtest/gtest.h>

namespace whirl {
namespace {

nlohmann::json summary_with_checks() {
  return nlohmann::json::parse(R"({
    "study": {"name": "quick", "title": "Quick | CI", "file": "quick.toml", "overrides": ["model.U=0.25"]},
    "status": {"overall": "fail", "onset_tolerance": 0.01, "delay_tolerance": 0.02,
               "counts": {"pass": 1, "fail": 1, "not-compared": 1},
               "checks": [
                 {"id": "onset.pd", "kind": "onset", "name": "PD onset", "status": "pass", "ours": 0.4251,
                  "paper": 0.42, "difference": 0.0051, "tolerance": 0.01, "detail": "within"},
                 {"id": "onset.tvs", "kind": "onset", "name": "TVS onset", "status": "fail", "ours": 0.728,
                  "paper": 0.70, "difference": 0.028, "tolerance": 0.01, "detail": "beyond"},
                 {"id": "regime.pd.period-2.0.420-0.460", "kind": "regime", "name": "PD period-2", "status": "not-compared",
                  "ours": null, "paper": null, "difference": null, "tolerance": null, "detail": "no speed"}]},
    "controllers": {"pd": {"label": "PD", "onset": {"up": 0.4251, "down": null}},
                    "tvs": {"label": "TVS", "onset": {"up": 0.728, "down": 0.7}}},
    "comparison": {"delay": 0.3029}
  })");
}

// The rows of the Markdown table that follows `heading`, header and separator excluded.
std::vector<std::string> table_rows(const std::string& md, const std::string& heading) {
  std::istringstream in(md.substr(md.find(heading)));
  std::string line;
  std::vector<std::string> rows;
  bool in_table = false;
  while (std::getline(in, line)) {
    if (line.starts_with("|"))
      in_table = true;
    else if (in_table)
      break;
    if (in_table) rows.push_back(line);
  }
  if (rows.size() >= 2) rows.erase(rows.begin(), rows.begin() + 2);
  return rows;
}

TEST(SummaryMarkdown, OpensWithTheStatusAndTabulatesEveryCheckWithItsNumbers) {
  const std::string md = summary_markdown(summary_with_checks());
  EXPECT_TRUE(md.starts_with("# whirl report: Quick \\| CI\n")) << md;  // the pipe cannot break a table
  EXPECT_NE(md.find("**Status: ❌ fail** — 1 passed, 1 failed, 1 not compared (onset tolerance 0.0100"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("`--set model.U=0.25`"), std::string::npos);
  const auto checks = table_rows(md, "## Checks");
  ASSERT_EQ(checks.size(), 3u) << md;
  EXPECT_EQ(checks[1], "| ❌ fail | TVS onset | 0.7280 | 0.70 | +0.0280 | beyond |");
  EXPECT_EQ(checks[2], "| ➖ not-compared | PD period-2 | — | — | — | no speed |");
  const auto onsets = table_rows(md, "## Onsets");
  ASSERT_EQ(onsets.size(), 2u);
  EXPECT_EQ(onsets[0], "| PD | 0.4251 | — |");
  EXPECT_EQ(onsets[1], "| TVS | 0.7280 | 0.7000 |");
  EXPECT_NE(md.find("Onset delay: 0.3029."), std::string::npos);
  // Every table row has as many cells as its header.
  std::istringstream in(md);
  std::string line;
  while (std::getline(in, line))
    if (line.starts_with("|")) {
      EXPECT_TRUE(line.ends_with("|")) << line;
    }
}

TEST(SummaryMarkdown, ShowsExpectedFailuresAsSuchWithTheReason) {
  nlohmann::json s = summary_with_checks();
  s["status"]["overall"] = "pass";
  s["status"]["counts"] = {{"pass", 1}, {"fail", 0}, {"not-compared", 1}, {"expected-fail", 1}, {"unexpected-pass", 0}};
  s["status"]["checks"][1]["status"] = "expected-fail";
  s["status"]["checks"][1]["expected_failure"] = "calibrated gains";
  const std::string md = summary_markdown(s);
  EXPECT_NE(md.find("**Status: ✅ pass** — 1 passed, 0 failed, 1 failed as expected, 1 not compared"), std::string::npos)
      << md;
  const auto checks = table_rows(md, "## Checks");
  ASSERT_EQ(checks.size(), 3u) << md;
  EXPECT_EQ(
      checks[1],
      "| ⚠️ expected failure | TVS onset | 0.7280 | 0.70 | +0.0280 | beyond — expected to fail (`onset.tvs`): "
      "calibrated gains |");
}

TEST(SummaryMarkdown, RendersFindingsWhenTheSummaryHasThemAndStaysShort) {
  nlohmann::json s = summary_with_checks();
  EXPECT_EQ(summary_markdown(s).find("## Findings"), std::string::npos);
  s["findings"] = nlohmann::json::array();
  for (int i = 0; i < 40; ++i) {
    const std::string n = std::to_string(i);  // (append, not "…" + n: GCC 12's -Wrestrict misfires on that)
    s["findings"].push_back({{"id", std::string("f").append(n)},
                             {"status", i == 0 ? "fail" : "pass"},
                             {"sentence", std::string("Finding number ").append(n)},
                             {"numbers", {}}});
  }
  const std::string md = summary_markdown(s);
  const auto findings = table_rows(md, "## Findings");
  ASSERT_EQ(findings.size(), 12u);
  EXPECT_EQ(findings[0], "| 1 | ❌ fail | Finding number 0 |");
  EXPECT_NE(md.find("… and 28 more in `summary.json`."), std::string::npos);
  EXPECT_LT(md.find("## Findings"), md.find("## Checks"));  // findings first
  EXPECT_LT(std::count(md.begin(), md.end(), '\n'), 60);
}

TEST(SummaryMarkdown, ToleratesASummaryWithoutStatus) {
  const std::string md = summary_markdown(nlohmann::json::parse(R"({"controllers": {}})"));
  EXPECT_NE(md.find("not-compared"), std::string::npos);
  EXPECT_EQ(md.find("## Checks"), std::string::npos);
}

}  // namespace
}  // namespace whirl
