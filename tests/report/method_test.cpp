// The report's Method section and docs/numerics.md state the same facts: every row method_facts() builds for
// reports/paper.toml appears in the documentation's settings table with the same value, and the table has no
// row the code does not produce. Change a tolerance in the code (or the paper's study) and this fails until
// the documentation says the same.
#include "report/method.hpp"

#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "../file_text.hpp"

#include "output/html.hpp"

namespace whirl {
namespace {

const std::string source_dir = WHIRL_SOURCE_DIR;

using whirl_test::slurp;

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  const auto last = s.find_last_not_of(" \t");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

// The rows `| `id` | setting | value |` between the method-facts markers of docs/numerics.md: id → value.
std::map<std::string, std::string> documented_facts(const std::string& markdown) {
  std::map<std::string, std::string> rows;
  const auto begin = markdown.find("<!-- method-facts: begin");
  const auto end = markdown.find("<!-- method-facts: end");
  if (begin == std::string::npos || end == std::string::npos || end < begin) return rows;
  std::istringstream lines(markdown.substr(begin, end - begin));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream parts(line.substr(1));
    while (std::getline(parts, cell, '|')) cells.push_back(trim(cell));
    if (cells.size() < 3) continue;
    std::string id = cells[0];
    if (id.size() >= 2 && id.front() == '`' && id.back() == '`') id = id.substr(1, id.size() - 2);
    rows[id] = cells[2];
  }
  return rows;
}

std::string expected_table(const std::vector<MethodFact>& facts) {
  std::string table = "| id | setting | value |\n|---|---|---|\n";
  for (const MethodFact& f : facts) table += "| `" + f.id + "` | " + f.setting + " | " + f.value + " |\n";
  return table;
}

TEST(MethodFacts, DocsNumericsTableMatchesWhatThePaperStudyReportPrints) {
  const Study study = load_study(source_dir + "/reports/paper.toml");
  const std::vector<MethodFact> facts = method_facts(study);
  const std::map<std::string, std::string> documented = documented_facts(slurp(source_dir + "/docs/numerics.md"));
  ASSERT_FALSE(documented.empty()) << "docs/numerics.md has no method-facts table; it should read:\n"
                                   << expected_table(facts);
  std::size_t matched = 0;
  for (const MethodFact& f : facts) {
    const auto row = documented.find(f.id);
    if (row == documented.end()) {
      ADD_FAILURE() << "docs/numerics.md does not document `" << f.id << "` (" << f.value << ")";
      continue;
    }
    EXPECT_EQ(row->second, f.value) << "docs/numerics.md states `" << f.id << "` differently from the report";
    matched += row->second == f.value;
  }
  for (const auto& [id, value] : documented) {
    const bool known = std::any_of(facts.begin(), facts.end(), [&](const MethodFact& f) { return f.id == id; });
    EXPECT_TRUE(known) << "docs/numerics.md documents `" << id << "`, which the report no longer prints";
  }
  if (matched != facts.size() || documented.size() != facts.size())
    ADD_FAILURE() << "the table in docs/numerics.md should read:\n" << expected_table(facts);
}

TEST(MethodFacts, FollowTheStudyNotFixedText) {
  const Study paper = load_study(source_dir + "/reports/paper.toml");
  const Study tighter =
      load_study(source_dir + "/reports/paper.toml",
                 {"simulation.tolerance=1e-10", "sweep.onset_tol=0.002", "simulation.method=\"rk4\""});
  auto value = [](const Study& s, const std::string& id) {
    for (const MethodFact& f : method_facts(s))
      if (f.id == id) return f.value;
    return std::string("(absent)");
  };
  EXPECT_EQ(value(paper, "tolerance"), "relative 1e-9, absolute 1e-11");
  EXPECT_EQ(value(tighter, "tolerance"), "(absent)") << "a fixed-step run has no step tolerance";
  EXPECT_EQ(value(tighter, "integrator"), "rk4: fixed-step Runge–Kutta 4, 800 steps per forcing period");
  EXPECT_EQ(value(paper, "onset_tol"), "first non-synchronous grid speed, bisected to 1e-4 in Ω");
  EXPECT_EQ(value(tighter, "onset_tol"), "first non-synchronous grid speed, bisected to 0.002 in Ω");
  EXPECT_NE(value(paper, "crossing").find("bisected to 1e-4"), std::string::npos) << "crossings use onset_tol";
  const Study saturated = load_study(source_dir + "/reports/paper.toml", {"model.saturation.enabled=true"});
  EXPECT_NE(value(saturated, "events").find("coil clip points"), std::string::npos);
  EXPECT_EQ(value(paper, "events").find("coil clip points"), std::string::npos);
}

TEST(MethodFacts, ValuesFitInAMarkdownTableCell) {
  for (const MethodFact& f : method_facts(load_study(source_dir + "/reports/paper.toml"))) {
    EXPECT_EQ(f.value.find('|'), std::string::npos) << f.id;
    EXPECT_EQ(f.setting.find('|'), std::string::npos) << f.id;
    EXPECT_FALSE(f.stage.empty()) << f.id;
  }
}

TEST(MethodFacts, TheReportTemplatePrintsEveryFactAsARow) {
  const Study study = load_study(source_dir + "/reports/paper.toml");
  nlohmann::json rows = nlohmann::json::array();
  for (const MethodFact& f : method_facts(study))
    rows.push_back({{"id", f.id}, {"stage", f.stage}, {"name", f.setting}, {"value", f.value}});
  const std::string html = render_report_html({{"title", "t"}, {"solver", rows}}, source_dir + "/templates");
  for (const MethodFact& f : method_facts(study))
    EXPECT_NE(html.find("<tr id=\"method-" + f.id + "\"><td>" + f.stage + "</td><th scope=\"row\">"), std::string::npos)
        << f.id;
  EXPECT_NE(html.find(">Method</h2>"), std::string::npos);
}

TEST(ToleranceText, SmallValuesAsPowersOfTenWithoutBinaryNoise) {
  EXPECT_EQ(tolerance_text(1e-9), "1e-9");
  EXPECT_EQ(tolerance_text(1e-11), "1e-11");
  EXPECT_EQ(tolerance_text(2.5e-4), "2.5e-4");
  EXPECT_EQ(tolerance_text(0.01), "0.01");
  EXPECT_EQ(tolerance_text(0.25), "0.25");
  EXPECT_EQ(tolerance_text(0.98), "0.98");
  EXPECT_EQ(tolerance_text(60.0), "60");
  EXPECT_EQ(tolerance_text(0.0), "0");
  EXPECT_EQ(tolerance_text(1e-9 / 100.0), "1e-11");
  EXPECT_EQ(tolerance_text(9.99999999999999e-5), "1e-4");
  EXPECT_EQ(tolerance_text(0.002), "0.002");
}

}  // namespace
}  // namespace whirl
