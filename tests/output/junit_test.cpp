#include "output/junit.hpp"

#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace whirl {
namespace {

namespace fs = std::filesystem;

nlohmann::json summary() {
  return nlohmann::json::parse(R"({
    "study": {"name": "quick"},
    "provenance": {"date": "2026-12-16T15:00:00Z"},
    "status": {"overall": "fail", "checks": [
      {"id": "onset.pd", "kind": "onset", "name": "PD onset within 0.01 of the paper's 0.42", "status": "pass",
       "detail": "ours 0.4251, paper 0.4200, difference +0.0051 within the tolerance 0.0100"},
      {"id": "onset.tvs", "kind": "onset", "name": "TVS onset <0.70> & \"more\"", "status": "fail",
       "detail": "ours 0.7280, paper 0.7000, difference +0.0280 beyond the tolerance 0.0100"},
      {"id": "regime.tvs.period-3.1.700-2.000", "kind": "regime", "name": "TVS period-3", "status": "not-compared",
       "detail": "not compared: no sweep speed in this range"}]}
  })");
}

int occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Junit, OneTestCasePerCheckWithFailuresCarryingTheNumbers) {
  const std::string xml = junit_xml(summary());
  EXPECT_EQ(occurrences(xml, "<testcase "), 3);
  EXPECT_NE(xml.find("<testsuite name=\"whirl.quick\" tests=\"3\" failures=\"1\" errors=\"0\" skipped=\"1\""),
            std::string::npos)
      << xml;
  EXPECT_EQ(occurrences(xml, "<failure "), 1);
  EXPECT_NE(xml.find("message=\"ours 0.7280, paper 0.7000, difference +0.0280 beyond the tolerance 0.0100\""),
            std::string::npos);
  EXPECT_NE(xml.find("name=\"TVS onset &lt;0.70&gt; &amp; &quot;more&quot;\""), std::string::npos);
  EXPECT_EQ(occurrences(xml, "<skipped "), 1);
  EXPECT_NE(xml.find("classname=\"whirl.quick.regime\""), std::string::npos);
}

TEST(Junit, ExpectedFailuresAreSkippedWithTheReasonAndAnUnexpectedPassFails) {
  nlohmann::json s = summary();
  s["status"]["checks"][1]["status"] = "expected-fail";
  s["status"]["checks"][1]["expected_failure"] = "calibrated gains";
  s["status"]["checks"].push_back({{"id", "delay"},
                                   {"kind", "delay"},
                                   {"name", "onset delay"},
                                   {"status", "unexpected-pass"},
                                   {"detail", "fixed: remove it from expected_failures (ours 0.28)"},
                                   {"expected_failure", "the onsets"}});
  const std::string xml = junit_xml(s);
  EXPECT_NE(xml.find("tests=\"4\" failures=\"1\" errors=\"0\" skipped=\"2\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<skipped message=\"expected failure: calibrated gains (ours 0.7280"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure type=\"unexpected-pass\" message=\"fixed: remove it from expected_failures"),
            std::string::npos)
      << xml;
}

// Each case carries the wall time of the sweeps that decided it; the suite their sum.
TEST(Junit, TestCasesCarryTheirRealTimes) {
  nlohmann::json s = summary();
  s["provenance"]["check_seconds"] = {{"onset.pd", 1.25}, {"onset.tvs", 0.5}};
  const std::string xml = junit_xml(s);
  EXPECT_NE(xml.find("name=\"PD onset within 0.01 of the paper&apos;s 0.42\" time=\"1.250\""), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("time=\"0.500\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"TVS period-3\" time=\"0.000\""), std::string::npos) << xml;  // not recorded
  EXPECT_NE(xml.find("skipped=\"1\" time=\"1.750\""), std::string::npos) << xml;
}

TEST(Junit, EscapesMarkupAndDropsControlCharacters) {
  EXPECT_EQ(junit_escape("a<b>&\"c'\x01\n"), "a&lt;b&gt;&amp;&quot;c&apos;&#10;");
}

TEST(Junit, NoChecksIsAnEmptySuite) {
  const std::string xml = junit_xml(nlohmann::json::object());
  EXPECT_NE(xml.find("tests=\"0\" failures=\"0\""), std::string::npos);
  EXPECT_EQ(xml.find("<testcase"), std::string::npos);
}

// Well-formed XML as a CI system's parser sees it: xmllint, when the machine has it (scripts/setup installs it).
TEST(Junit, IsWellFormedForXmllint) {
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint not installed (libxml2-utils)";
  const fs::path file = fs::temp_directory_path() / ("whirl-junit-" + std::to_string(getpid()) + ".xml");
  std::ofstream(file) << junit_xml(summary());
  EXPECT_EQ(std::system(("xmllint --noout " + file.string()).c_str()), 0);
  std::ofstream(file) << "<testsuites><testcase></testsuites>";  // the check can fail: a broken file
  EXPECT_NE(std::system(("xmllint --noout " + file.string() + " 2>/dev/null").c_str()), 0);
  fs::remove(file);
}

}  // namespace
}  // namespace whirl
