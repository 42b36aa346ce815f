#include "output/summary_markdown.hpp"

#include <nlohmann/json.hpp>

#include "base/number_text.hpp"

namespace whirl {

namespace {

constexpr std::size_t max_findings = 12;  // the digest stays short; summary.json has them all

std::string text_of(const nlohmann::json& j, const char* key, const std::string& fallback = "") {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

std::string number_text(const nlohmann::json& j, int decimals, bool sign = false) {
  if (!j.is_number()) return "—";
  return sign ? signed_fixed(j.get<double>(), decimals) : fixed(j.get<double>(), decimals);
}

std::string status_badge(const std::string& status) {
  if (status == "pass") return "✅ pass";
  if (status == "fail") return "❌ fail";
  if (status == "expected-fail") return "⚠️ expected failure";
  if (status == "unexpected-pass") return "❌ unexpected pass";
  return "➖ " + (status.empty() ? std::string("not-compared") : status);
}

}  // namespace

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string summary_markdown(const nlohmann::json& summary) {
  const nlohmann::json empty = nlohmann::json::object();
  const nlohmann::json& study = summary.contains("study") ? summary["study"] : empty;
  const nlohmann::json& status =
      summary.contains("status") && summary["status"].is_object() ? summary["status"] : empty;
  const std::string overall = text_of(status, "overall", "not-compared");
  std::string md =
      "# whirl report: " + markdown_cell(text_of(study, "title", text_of(study, "name", "study"))) + "\n\n";

  const nlohmann::json& counts = status.contains("counts") ? status["counts"] : empty;
  const int expected = counts.value("expected-fail", 0), unexpected = counts.value("unexpected-pass", 0);
  md += "**Status: " + status_badge(overall) + "** — " + std::to_string(counts.value("pass", 0)) + " passed, " +
        std::to_string(counts.value("fail", 0)) + " failed, " +
        (expected > 0 ? std::to_string(expected) + " failed as expected, " : std::string()) +
        (unexpected > 0 ? std::to_string(unexpected) + " expected to fail but passed, " : std::string()) +
        std::to_string(counts.value("not-compared", 0)) + " not compared (onset tolerance " +
        number_text(status.value("onset_tolerance", nlohmann::json()), 4) + ", delay tolerance " +
        number_text(status.value("delay_tolerance", nlohmann::json()), 4) + "). Study `" +
        markdown_cell(text_of(study, "file", "?")) + "`";
  if (study.contains("overrides") && study["overrides"].is_array() && !study["overrides"].empty()) {
    md += " with";
    for (const auto& o : study["overrides"])
      md += " `--set " + markdown_cell(o.is_string() ? o.get<std::string>() : o.dump()) + "`";
  }
  md += ".\n";

  if (summary.contains("findings") && summary["findings"].is_array() && !summary["findings"].empty()) {
    const nlohmann::json& findings = summary["findings"];
    md += "\n## Findings\n\n| # | status | finding |\n|---|---|---|\n";
    for (std::size_t i = 0; i < findings.size() && i < max_findings; ++i) {
      const nlohmann::json& f = findings[i];
      md += "| " + std::to_string(i + 1) + " | " + status_badge(text_of(f, "status")) + " | " +
            markdown_cell(text_of(f, "sentence", text_of(f, "id"))) + " |\n";
    }
    if (findings.size() > max_findings)
      md += "\n… and " + std::to_string(findings.size() - max_findings) + " more in `summary.json`.\n";
  }

  if (status.contains("checks") && status["checks"].is_array() && !status["checks"].empty()) {
    md +=
        "\n## Checks against the paper\n\n| status | check | ours | paper | difference | detail "
        "|\n|---|---|---|---|---|---|\n";
    for (const nlohmann::json& c : status["checks"]) {
      const bool numeric = c.value("kind", "") != "regime";
      md += "| " + status_badge(text_of(c, "status")) + " | " + markdown_cell(text_of(c, "name", text_of(c, "id"))) +
            " | " + (numeric ? number_text(c.value("ours", nlohmann::json()), 4) : "—") + " | " +
            (numeric ? number_text(c.value("paper", nlohmann::json()), 2) : "—") + " | " +
            (numeric ? number_text(c.value("difference", nlohmann::json()), 4, true) : "—") + " | " +
            markdown_cell(text_of(c, "detail")) +
            (text_of(c, "expected_failure").empty() ? ""
                                                    : " — expected to fail (`" + markdown_cell(text_of(c, "id")) +
                                                          "`): " + markdown_cell(text_of(c, "expected_failure"))) +
            " |\n";
    }
  }

  if (summary.contains("controllers") && summary["controllers"].is_object() && !summary["controllers"].empty()) {
    md += "\n## Onsets of non-synchronous response\n\n| controller | up | down |\n|---|---|---|\n";
    for (const auto& [name, c] : summary["controllers"].items()) {
      const nlohmann::json& onset = c.contains("onset") ? c["onset"] : empty;
      md += "| " + markdown_cell(text_of(c, "label", name)) + " | " +
            number_text(onset.value("up", nlohmann::json()), 4) + " | " +
            number_text(onset.value("down", nlohmann::json()), 4) + " |\n";
    }
    if (summary.contains("comparison") && summary["comparison"].contains("delay"))
      md += "\nOnset delay: " + number_text(summary["comparison"]["delay"], 4) + ".\n";
  }
  md += "\nThe full report is `index.html` beside this file; every number is in `summary.json`.\n";
  return md;
}

}  // namespace whirl
